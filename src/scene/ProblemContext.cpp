#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/scene/ProblemContext.h>
#include <ompl_mgs/scene/RequestYaml.h>
#include <ompl_mgs/scene/SceneYaml.h>

#include <algorithm>
#include <cmath>

namespace ompl_mgs
{
    namespace
    {
        std::string fieldOf(const std::string& file, const std::string& field)
        {
            return file.empty() ? field : file + ": " + field;
        }

        /// Writes a joint state into full positions; names must be robot joints (mimic and fixed joints,
        /// which have no variable of their own, are skipped).
        void applyJointState(const RobotModel& robot, const JointState& state, const std::string& where,
                             std::vector<double>& positions)
        {
            for (std::size_t i = 0; i < state.names.size(); ++i)
            {
                const int variable = robot.variableIndex(state.names[i]);
                if (variable >= 0)
                {
                    positions[static_cast<std::size_t>(variable)] = state.positions[i];
                    continue;
                }
                const int joint = robot.jointIndex(state.names[i]);
                if (joint >= 0 && robot.joint(static_cast<std::size_t>(joint)).variableCount == 0)
                    continue;
                throw InputError(where + ".name[" + std::to_string(i) + "]",
                                 "unknown joint '" + state.names[i] + "'");
            }
        }

        std::string joinNames(const std::vector<std::string>& names)
        {
            std::string text;
            for (const std::string& name : names)
                text += (text.empty() ? "" : ", ") + name;
            return text.empty() ? "none" : text;
        }
    }  // namespace

    ProblemContext::ProblemContext(const ompl::base::StateSpacePtr& stateSpace) : start(stateSpace) {}

    std::shared_ptr<ProblemContext> ProblemContext::load(const ProblemFiles& files)
    {
        if (files.urdf.empty())
            throw InputError("--urdf", "a URDF file is required");
        PackageResolver packages;
        for (const auto& [name, dir] : files.packages)
            packages.addPackage(name, dir);
        std::shared_ptr<const RobotModel> robot = RobotModel::load(files.urdf, files.srdf, packages);
        PlanningScene scene = files.scene.empty() ? PlanningScene() : readPlanningScene(files.scene);
        MotionPlanRequest request =
            files.request.empty() ? MotionPlanRequest() : readMotionPlanRequest(files.request);
        return build(std::move(robot), std::move(scene), files.scene, std::move(request), files.request,
                     files.group, packages, files.motionResolution, files.padding, files.validity);
    }

    std::shared_ptr<ProblemContext> ProblemContext::build(
        std::shared_ptr<const RobotModel> robot, PlanningScene scene, const std::string& sceneFile,
        MotionPlanRequest request, const std::string& requestFile, const std::string& groupOverride,
        const PackageResolver& packages, double motionResolution, double padding, ValidityOptions validity)
    {
        if (!robot)
            throw std::invalid_argument("ProblemContext::build: no robot");
        if (!(motionResolution > 0.0) || !std::isfinite(motionResolution))
            throw InputError("motion resolution", "must be a positive number of radians");

        const std::string groupName = groupOverride.empty() ? request.groupName : groupOverride;
        const std::string groupWhere = groupOverride.empty() ? fieldOf(requestFile, "group_name") : "--group";
        if (groupName.empty())
            throw InputError(groupWhere, "no planning group (give --group or the request's group_name)");
        if (!robot->hasGroup(groupName))
            throw InputError(groupWhere, "unknown group '" + groupName +
                                             "' (groups: " + joinNames(robot->groupNames()) + ")");
        const PlanningGroup& group = robot->group(groupName);
        if (group.variables.empty())
            throw InputError(groupWhere, "group '" + groupName + "' has no movable joint");

        std::vector<double> startPositions = robot->defaultPositions();
        applyJointState(*robot, scene.robotState, fieldOf(sceneFile, "robot_state.joint_state"),
                        startPositions);
        applyJointState(*robot, request.startState, fieldOf(requestFile, "start_state.joint_state"),
                        startPositions);

        // Scene frames: robot links at the start state; "world" is the planning frame unless a link has
        // that name (MoveIt's usual virtual joint from "world" to the root link).
        std::vector<Eigen::Isometry3d> linkPoses(robot->linkCount());
        robot->forwardKinematics(startPositions.data(), linkPoses.data());
        const auto frames = [&](const std::string& frame) -> std::optional<Eigen::Isometry3d>
        {
            const std::string name = !frame.empty() && frame[0] == '/' ? frame.substr(1) : frame;
            const int link = robot->linkIndex(name);
            if (link >= 0)
                return linkPoses[static_cast<std::size_t>(link)];
            if (name == "world" || name.empty())
                return Eigen::Isometry3d::Identity();
            return std::nullopt;
        };
        std::shared_ptr<const CollisionWorld> world =
            CollisionWorld::fromScene(scene, sceneFile.empty() ? "scene" : sceneFile, frames, packages);

        ompl::base::StateSpacePtr space = makeGroupStateSpace(*robot, group);
        auto context = std::make_shared<ProblemContext>(space);
        context->space = space;
        context->si = std::make_shared<ompl::base::SpaceInformation>(space);
        context->checker = std::make_shared<RobotValidityChecker>(context->si, robot, group, world,
                                                                  startPositions, padding, validity.states);
        context->si->setStateValidityChecker(context->checker);
        if (validity.states == StateCheck::Covers || validity.motions == MotionCheck::Certified)
        {
            context->motionValidator =
                std::make_shared<RobotMotionValidator>(context->si.get(), context->checker, validity.motions);
            context->si->setMotionValidator(context->motionValidator);
        }
        context->validity = validity;
        // OMPL sets the motion check step as a fraction of the space's extent; make it motionResolution.
        context->si->setStateValidityCheckingResolution(
            std::min(1.0, motionResolution / space->getMaximumExtent()));
        context->si->setup();
        context->motionResolution = motionResolution;
        context->padding = padding;

        const GroupStateMapping& mapping = context->checker->mapping();
        mapping.fromFull(*space, startPositions.data(), context->start.get());

        for (std::size_t i = 0; i < request.goals.size(); ++i)
        {
            const GoalConstraints& goal = request.goals[i];
            const std::string goalField = fieldOf(requestFile, "goal_constraints[" + std::to_string(i) + "]");
            if (goal.isJointGoal())
            {
                std::vector<double> positions = startPositions;
                for (std::size_t j = 0; j < goal.jointConstraints.size(); ++j)
                {
                    const JointConstraint& c = goal.jointConstraints[j];
                    const std::string where =
                        goalField + ".joint_constraints[" + std::to_string(j) + "].joint_name";
                    const int variable = robot->variableIndex(c.jointName);
                    if (variable < 0)
                        throw InputError(where, "unknown joint '" + c.jointName + "'");
                    const bool inGroup = std::find(group.variables.begin(), group.variables.end(),
                                                   variable) != group.variables.end();
                    // A constraint on a joint the group cannot move is harmless if the start already meets
                    // it.
                    const double tolerance = std::max({c.toleranceAbove, c.toleranceBelow, 1e-9});
                    if (!inGroup &&
                        std::abs(c.position - startPositions[static_cast<std::size_t>(variable)]) > tolerance)
                        throw InputError(where, "joint '" + c.jointName + "' is not in group '" + groupName +
                                                    "' and the goal moves it");
                    positions[static_cast<std::size_t>(variable)] = c.position;
                }
                ompl::base::ScopedState<> state(space);
                mapping.fromFull(*space, positions.data(), state.get());
                context->jointGoals.push_back(state);
                context->jointGoalIndices.push_back(i);
            }
            else if (goal.isPoseGoal())
            {
                for (std::size_t j = 0; j < goal.positionConstraints.size(); ++j)
                    if (robot->linkIndex(goal.positionConstraints[j].linkName) < 0)
                        throw InputError(
                            goalField + ".position_constraints[" + std::to_string(j) + "].link_name",
                            "unknown link '" + goal.positionConstraints[j].linkName + "'");
                for (std::size_t j = 0; j < goal.orientationConstraints.size(); ++j)
                    if (robot->linkIndex(goal.orientationConstraints[j].linkName) < 0)
                        throw InputError(
                            goalField + ".orientation_constraints[" + std::to_string(j) + "].link_name",
                            "unknown link '" + goal.orientationConstraints[j].linkName + "'");
                context->poseGoalIndices.push_back(i);
            }
            else
            {
                throw InputError(goalField, "a goal that mixes joint and pose constraints is not supported");
            }
        }

        context->robot = std::move(robot);
        context->scene = std::move(scene);
        context->request = std::move(request);
        context->sceneFile = sceneFile;
        context->requestFile = requestFile;
        context->group = group;
        context->startPositions = std::move(startPositions);
        context->world = std::move(world);
        return context;
    }

    ompl::base::ProblemDefinitionPtr ProblemContext::makeProblemDefinition(
        const PoseGoalFactory& poseGoalFactory) const
    {
        auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
        pdef->addStartState(start);
        const std::string where = fieldOf(requestFile, "goal_constraints");
        if (!poseGoalIndices.empty() && poseGoalFactory)
        {
            if (poseGoalIndices.size() != 1 || !jointGoals.empty())
                throw InputError(where, "a request with a pose goal must have exactly one goal");
            pdef->setGoal(poseGoalFactory(*this, poseGoalIndices.front()));
            return pdef;
        }
        if (jointGoals.empty())
            throw InputError(where, poseGoalIndices.empty() ? "the request has no goal"
                                                            : "pose goals need a pose goal factory");
        if (jointGoals.size() == 1)
        {
            pdef->setGoalState(jointGoals.front());
            return pdef;
        }
        auto goals = std::make_shared<ompl::base::GoalStates>(si);
        for (const auto& goal : jointGoals)
            goals->addState(goal);
        pdef->setGoal(goals);
        return pdef;
    }

    std::vector<double> ProblemContext::fullPositions(const ompl::base::State* state) const
    {
        std::vector<double> positions(robot->variableCount());
        checker->mapping().toFull(*space, state, positions.data());
        return positions;
    }
}  // namespace ompl_mgs
