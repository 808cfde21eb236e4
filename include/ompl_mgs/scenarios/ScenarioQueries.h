#pragma once
// Turns scenario environments into planning problems: for problem number `index`, draws an environment, then
// a start and a goal configuration from its endpoints (Reach: an end-effector pose in the task region solved
// by IK from several seeds; Tucked: a base pose with the arm folded), each accepted only when the FCL
// validity checker accepts it, and writes them as MoveIt requests: a joint goal (joint_constraints with small
// tolerances) and a pose goal (position + orientation constraints on the end-effector link) of the same
// configuration. Everything is drawn from ScenarioRandom(seed, scenarioStream(name), index): same arguments,
// same problem, bit for bit. With a clearance c > 0 an endpoint must also pass the checker with c of link
// padding (every link the group moves at least c from every obstacle), so the problems can be planned with
// any padding up to c.

#include <ompl_mgs/scenarios/ScenarioCatalog.h>
#include <ompl_mgs/robot/RobotModel.h>
#include <ompl_mgs/scene/MotionPlanRequest.h>
#include <ompl_mgs/scene/PlanningScene.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace ompl_mgs
{
    /// Start and goal clearance of the committed problem sets (metres): above the benchmarks' padding of 0.01.
    constexpr double DEFAULT_SCENARIO_CLEARANCE = 0.012;

    struct ScenarioQuerySettings
    {
        int environmentAttempts{40};     ///< environments drawn for one problem before giving up
        int endpointAttempts{25};        ///< targets drawn per endpoint in one environment
        int seedsPerTarget{6};           ///< IK seeds per target
        double seedNoise{0.6};           ///< radians of uniform noise around the ready posture (arm joints)
        double jointTolerance{1e-3};     ///< joint goal tolerance above and below (radians or metres)
        double positionTolerance{0.01};  ///< pose goal: radius of the sphere around the goal position
        double orientationTolerance{0.05};  ///< pose goal: absolute tolerance about each axis (radians)
        double allowedPlanningTime{5.0};
        /// Metres every link the group moves keeps from the world at the start and the goal (checked as
        /// RobotValidityChecker padding; static links and self-collision as without it). The default is
        /// what the committed sets use, so that the benchmarks' 1 cm padding leaves every query solvable;
        /// 0 = no requirement (the sets of earlier versions, bit for bit).
        double clearance{DEFAULT_SCENARIO_CLEARANCE};
    };

    struct ScenarioProblem
    {
        std::string scenario;
        std::uint32_t index{0};
        PlanningScene scene;
        MotionPlanRequest jointRequest;
        /// Empty group name when the scenario has no end effector (the navigation domain).
        MotionPlanRequest poseRequest;
        std::vector<double> start;  ///< full robot positions (model variable order)
        std::vector<double> goal;
        int environmentsDrawn{0};  ///< how many environments were drawn until one gave a valid pair
        /// Endpoint candidates valid without padding but rejected for coming closer than the clearance.
        int clearanceRejections{0};
    };

    class ScenarioQueryGenerator
    {
      public:
        /// model: the scenario's robot (scenarioRobotInfo(...).urdf + srdf). @throws InputError for an
        /// unknown scenario, a model without the scenario's group or end-effector link, or a negative or
        /// non-finite clearance
        ScenarioQueryGenerator(const std::string& scenario, std::shared_ptr<const RobotModel> model,
                               ScenarioQuerySettings settings = ScenarioQuerySettings());

        /// Problem `index` for `seed`. @throws InputError when no environment gave a valid start and goal
        ScenarioProblem generate(std::uint32_t seed, std::uint32_t index) const;

        const std::string& scenario() const { return scenario_; }
        const ScenarioRobotInfo& robotInfo() const { return info_; }

      private:
        struct Impl;
        std::string scenario_;
        std::shared_ptr<const RobotModel> model_;
        ScenarioQuerySettings settings_;
        ScenarioRobotInfo info_;
    };
}  // namespace ompl_mgs
