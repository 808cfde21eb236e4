#pragma once
// One randomised instance of a scenario environment: the obstacles (a MoveIt planning scene) and where the
// start and the goal of a query may lie. The generators (ScenarioPanda.h, ScenarioMobile.h) make these; the
// query generator (ScenarioQueries.h) turns the endpoints into valid robot configurations.

#include <ompl_mgs/scenarios/ScenarioRandom.h>
#include <ompl_mgs/scene/PlanningScene.h>

#include <Eigen/Core>
#include <string>
#include <vector>

namespace ompl_mgs
{
    /// An axis-aligned box of positions in the planning frame.
    struct ScenarioBox
    {
        Eigen::Vector3d lower{Eigen::Vector3d::Zero()};
        Eigen::Vector3d upper{Eigen::Vector3d::Zero()};

        /// A uniformly drawn point (x, then y, then z).
        Eigen::Vector3d sample(ScenarioRandom& random) const;
        bool contains(const Eigen::Vector3d& point) const;
        /// Non-degenerate: lower <= upper on every axis.
        bool valid() const;
    };

    /// Where one end (start or goal) of a query lies.
    struct ScenarioEndpoint
    {
        enum class Kind
        {
            /// The end effector at a position drawn in one of the regions, reached through IK.
            Reach,
            /// Mobile robots only: the arm in its tucked configuration, the base (x, y) drawn in one of the
            /// regions (z unused) and its heading in baseYaw +- baseYawJitter.
            Tucked
        };

        Kind kind{Kind::Reach};
        std::vector<ScenarioBox> regions;  ///< one is chosen uniformly, then a point in it
        /// Reach: the direction the tool z axis points in the world, turned about the world z axis by a yaw
        /// drawn in +-yawJitter and rolled about itself by a roll drawn in +-rollJitter.
        Eigen::Vector3d approach{0.0, 0.0, -1.0};
        double yawJitter{0.0};
        double rollJitter{0.0};
        /// Mobile robots, Tucked: the base heading is drawn in baseYaw +- baseYawJitter.
        double baseYaw{0.0};
        double baseYawJitter{0.0};
        /// Mobile robots, Reach: IK seeds place the base at standoff in [standoffMin, standoffMax] from the
        /// target along baseDirection (x, y; from the target towards the base), shifted sideways by up to
        /// +-lateral, facing the target.
        Eigen::Vector2d baseDirection{-1.0, 0.0};
        double standoffMin{0.6};
        double standoffMax{0.9};
        double lateral{0.2};
    };

    enum class ScenarioRobot
    {
        Panda,
        RidgebackUr10e
    };

    struct ScenarioEnvironment
    {
        std::string scenario;
        ScenarioRobot robot{ScenarioRobot::Panda};
        std::string group;  ///< the planning group of the queries (set by makeScenarioEnvironment)
        PlanningScene scene;
        ScenarioEndpoint start;
        ScenarioEndpoint goal;
        /// Start and goal end-effector positions closer than this are redrawn (keeps queries non-trivial).
        double minimumSeparation{0.2};
    };
}  // namespace ompl_mgs
