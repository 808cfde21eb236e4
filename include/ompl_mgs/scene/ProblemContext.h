#pragma once
// Everything a planning program needs for one query, loaded from files: the robot (URDF + SRDF), the scene
// and the request (MoveIt YAML), the group's state space, a SpaceInformation with the FCL validity checker
// and a motion resolution that holds for arms, the start state and the joint-space goal states.
// mgs_plan and mgs_benchmark both build their problems through it.
//
// Start state: the robot's default positions, overwritten by the scene's robot_state, then by the
// request's start_state. Joints outside the group stay there for the whole query.
// Checking: ProblemFiles::validity (default: the cover checker and certified motions; docs/scene.md).
// Joint goals: the start state with the goal's joint constraints applied (group joints a goal does not name
// keep their start value).
// Pose goals (position + orientation constraints) are kept as data here (poseGoalIndices); turning them
// into OMPL goals is the job of a PoseGoalFactory, passed to makeProblemDefinition (see PoseGoal.h).

#include <ompl/base/Goal.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl_mgs/robot/GroupStateSpace.h>
#include <ompl_mgs/robot/PackageResolver.h>
#include <ompl_mgs/robot/RobotModel.h>
#include <ompl_mgs/scene/CollisionWorld.h>
#include <ompl_mgs/scene/MotionPlanRequest.h>
#include <ompl_mgs/scene/PlanningScene.h>
#include <ompl_mgs/scene/RobotMotionValidator.h>
#include <ompl_mgs/scene/RobotValidityChecker.h>
#include <ompl_mgs/scene/ValidityOptions.h>

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace ompl_mgs
{
    /// The files and options of one query (what mgs_plan's flags give).
    struct ProblemFiles
    {
        std::string urdf;
        std::string srdf;  ///< "" = none
        std::vector<std::pair<std::string, std::string>>
            packages;         ///< NAME, DIR (searched before ROS_PACKAGE_PATH)
        std::string scene;    ///< "" = empty world
        std::string request;  ///< "" = no request (start from the scene's robot state, no goals)
        std::string group;    ///< overrides the request's group_name when not empty
        /// Longest joint-space motion (radians, Euclidean over the group's joints) checked as one step; the
        /// default of 1 degree moves a Panda's hand by at most about 2 cm per step for a single joint.
        double motionResolution{0.017453292519943295};
        /// Metres the links the group moves grow by against the world (RobotValidityChecker padding; static
        /// links and self-collision keep the real shapes). A motion step of 1 degree moves a point r metres
        /// from a joint axis by about r * 0.0175 m, so halfway between two checked states it is at most
        /// r * 0.0087 m from a checked pose: 0.01 covers points within about 1.1 m of the axis.
        double padding{0.0};
        /// How states and motions are checked: by default the cover checker (FCL's answers, faster) and
        /// certified motions (every state of a valid motion is valid). StateCheck::Fcl with
        /// MotionCheck::Sampled is FCL with OMPL's DiscreteMotionValidator (the checking of earlier
        /// versions).
        ValidityOptions validity{};
    };

    class ProblemContext
    {
      public:
        /// Makes the OMPL goal of the request's goal goalIndex, a pose goal (GoalConstraints::isPoseGoal()).
        using PoseGoalFactory =
            std::function<ompl::base::GoalPtr(const ProblemContext& context, std::size_t goalIndex)>;

        /// Loads and checks everything. @throws InputError naming the file and field at fault
        static std::shared_ptr<ProblemContext> load(const ProblemFiles& files);

        /// Builds a context from data already in memory (tests, generators). sceneFile and requestFile name
        /// the sources in errors and anchor relative mesh paths; padding as ProblemFiles::padding.
        /// @throws InputError
        static std::shared_ptr<ProblemContext> build(
            std::shared_ptr<const RobotModel> robot, PlanningScene scene, const std::string& sceneFile,
            MotionPlanRequest request, const std::string& requestFile, const std::string& groupOverride,
            const PackageResolver& packages, double motionResolution = ProblemFiles().motionResolution,
            double padding = 0.0, ValidityOptions validity = {});

        /// A problem definition with the start state and the goals: the joint goals as one GoalState (one
        /// goal) or GoalStates (several); pose goals through poseGoalFactory. A request whose goals are all
        /// pose goals needs a factory; a request that mixes both kinds uses only the joint goals when no
        /// factory is given. @throws InputError when the request has no goal that can be built
        ompl::base::ProblemDefinitionPtr makeProblemDefinition(
            const PoseGoalFactory& poseGoalFactory = {}) const;

        /// Full robot positions of a group state (a copy; for reports and tests, not for hot loops).
        std::vector<double> fullPositions(const ompl::base::State* state) const;

        std::shared_ptr<const RobotModel> robot;
        PlanningScene scene;
        MotionPlanRequest request;
        std::string sceneFile;
        std::string requestFile;
        PlanningGroup group;
        std::vector<double> startPositions;  ///< full robot positions (model variable order)
        std::shared_ptr<const CollisionWorld> world;
        ompl::base::StateSpacePtr space;
        ompl::base::SpaceInformationPtr si;  ///< set up, with checker and motion resolution
        std::shared_ptr<RobotValidityChecker> checker;
        /// si's motion validator; null when OMPL's DiscreteMotionValidator is used (StateCheck::Fcl with
        /// MotionCheck::Sampled).
        std::shared_ptr<RobotMotionValidator> motionValidator;
        ValidityOptions validity;
        double motionResolution{0.0};
        double padding{0.0};  ///< of the checker's moving links (metres)
        ompl::base::ScopedState<> start;
        /// The joint goals, in request order, and the index of each in request.goals.
        std::vector<ompl::base::ScopedState<>> jointGoals;
        std::vector<std::size_t> jointGoalIndices;
        /// The request's pose goals (indices into request.goals).
        std::vector<std::size_t> poseGoalIndices;

        /// Use load() or build(); public for std::make_shared.
        explicit ProblemContext(const ompl::base::StateSpacePtr& stateSpace);
    };
}  // namespace ompl_mgs
