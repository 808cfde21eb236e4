#include <ompl/base/PlannerData.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/view/PlanView.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "SavedPlan.h"
#include "ViewKinematics.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_mgs
{
    namespace
    {
        void appendPoses(const std::vector<Eigen::Isometry3d>& poses, std::vector<float>& out)
        {
            for (const Eigen::Isometry3d& pose : poses)
                for (double v : poseValues(pose))
                    out.push_back(static_cast<float>(v));
        }

        std::string fileName(const std::string& path)
        {
            const std::size_t slash = path.find_last_of('/');
            return slash == std::string::npos ? path : path.substr(slash + 1);
        }

        /// Shapes by their FCL geometry: a geometry shared by several bodies is sent once.
        class ShapeTable
        {
          public:
            explicit ShapeTable(std::vector<ViewShape>& shapes) : shapes_(shapes) {}
            std::size_t add(const std::shared_ptr<fcl::CollisionGeometryd>& geometry)
            {
                const auto found = index_.find(geometry.get());
                if (found != index_.end())
                    return found->second;
                shapes_.push_back(viewShape(*geometry));
                index_.emplace(geometry.get(), shapes_.size() - 1);
                return shapes_.size() - 1;
            }

          private:
            std::vector<ViewShape>& shapes_;
            std::map<const fcl::CollisionGeometryd*, std::size_t> index_;  // lookup only: order is insertion
        };

        int endEffectorIndex(const ProblemContext& context, const std::string& requested)
        {
            const std::string& name = requested.empty() ? context.group.tipLink : requested;
            const int link = context.robot->linkIndex(name);
            if (link < 0)
                throw InputError("--end-effector",
                                 "unknown link '" + name + "' of robot '" + context.robot->name() + "'");
            return link;
        }

        /// The position the first pose goal asks for, in the planning frame, when its frame is known.
        std::optional<Eigen::Vector3d> poseGoalTarget(const ProblemContext& context,
                                                      const std::vector<Eigen::Isometry3d>& startPoses)
        {
            for (std::size_t i : context.poseGoalIndices)
            {
                const GoalConstraints& goal = context.request.goals[i];
                if (goal.positionConstraints.empty() || goal.positionConstraints[0].regionPoses.empty())
                    continue;
                const PositionConstraint& c = goal.positionConstraints[0];
                const Eigen::Vector3d p = c.regionPoses[0].position;
                if (c.frameId.empty())
                    return p;
                const int link = context.robot->linkIndex(c.frameId);
                if (link >= 0)
                    return startPoses[static_cast<std::size_t>(link)] * p;
            }
            return std::nullopt;
        }

        /// The query: obstacles, robot shapes, start and goal poses, and what is unusual about them.
        PlanViewData sceneView(const ProblemContext& context, ViewKinematics& kinematics, int endEffector)
        {
            PlanViewData view;
            view.robot = context.robot->name();
            view.group = context.group.name;
            view.scene = context.sceneFile;
            view.request = context.requestFile;
            view.endEffector = context.robot->linkName(static_cast<std::size_t>(endEffector));
            ShapeTable shapes(view.shapes);
            for (std::size_t i = 0; i < context.world->bodyCount(); ++i)
            {
                const CollisionWorld::Body& body = context.world->body(i);
                view.obstacles.push_back(
                    {shapes.add(body.geometry), body.pose, body.objectId + ": " + body.description});
            }
            std::size_t robotShapes = 0, meshes = 0;
            for (std::size_t l = 0; l < context.robot->linkCount(); ++l)
            {
                ViewLink link;
                link.name = context.robot->linkName(l);
                const int joint = context.robot->parentJointOfLink(l);
                link.parent =
                    joint < 0 ? -1 : context.robot->joint(static_cast<std::size_t>(joint)).parentLink;
                for (const LinkGeometry& g : context.robot->collisionGeometry(l))
                {
                    const std::size_t s = shapes.add(g.geometry);
                    link.shapes.push_back({s, g.origin, link.name + ": " + g.description});
                    ++robotShapes;
                    meshes += view.shapes[s].kind == "mesh" ? 1 : 0;
                }
                view.links.push_back(std::move(link));
            }

            const auto& start = kinematics.posesOfFull(context.startPositions);
            appendPoses(start, view.startPoses);
            view.goalTarget = poseGoalTarget(context, start);
            if (!context.jointGoals.empty())
                appendPoses(kinematics.poses(context.jointGoals.front().get()), view.goalPoses);

            if (view.obstacles.empty())
                view.notes.push_back("the scene has no obstacles");
            if (robotShapes == 0)
                view.notes.push_back("robot '" + view.robot +
                                     "' has no collision geometry: its links are drawn as a skeleton");
            else if (meshes == 0)
                view.notes.push_back("robot '" + view.robot +
                                     "' has no meshes: its collision primitives are drawn");
            if (context.request.goals.empty())
                view.notes.push_back("the request has no goal");
            else if (context.jointGoals.empty())
                view.notes.push_back(view.goalTarget
                                         ? "pose goal: the target position is marked"
                                         : "no goal state to draw (pose goal in an unknown frame)");
            if (const auto why = context.checker->explainInvalid(context.start.get()))
                view.notes.push_back("the start is invalid: " + *why);
            if (!context.jointGoals.empty())
                if (const auto why = context.checker->explainInvalid(context.jointGoals.front().get()))
                    view.notes.push_back("the goal is invalid: " + *why);
            return view;
        }

        /// Path frames: the states, with states interpolated between them so the robot moves at most
        /// options.frameStep per frame (coarser when the path would need more than maxFrames).
        void addPath(PlanViewData& view, const ProblemContext& context, ViewKinematics& kinematics,
                     int endEffector, const std::vector<const ob::State*>& states,
                     const PlanViewOptions& options)
        {
            if (states.empty())
                return;
            double length = 0.0;
            for (std::size_t i = 1; i < states.size(); ++i)
                length += context.space->distance(states[i - 1], states[i]);
            const std::size_t budget = std::max<std::size_t>(options.maxFrames, states.size());
            const double step = std::max(options.frameStep, length / double(budget - states.size() + 1));
            ob::State* between = context.space->allocState();
            std::vector<std::uint32_t> invalid;
            std::optional<std::string> firstReason;
            const auto addFrame = [&](const ob::State* s)
            {
                const auto frame = static_cast<std::uint32_t>(view.frameCount());
                const auto& poses = kinematics.poses(s);
                appendPoses(poses, view.pathPoses);
                const Eigen::Vector3d ee = poses[static_cast<std::size_t>(endEffector)].translation();
                for (int k = 0; k < 3; ++k)
                    view.endEffectorPath.push_back(static_cast<float>(ee[k]));
                if (!context.si->isValid(s))
                {
                    if (!firstReason)
                        firstReason = context.checker->explainInvalid(s);
                    invalid.push_back(frame);
                }
            };
            for (std::size_t i = 0; i < states.size(); ++i)
            {
                if (i > 0)
                {
                    const double d = context.space->distance(states[i - 1], states[i]);
                    const std::size_t pieces = std::max<std::size_t>(1, std::size_t(std::ceil(d / step)));
                    for (std::size_t k = 1; k < pieces; ++k)
                    {
                        context.space->interpolate(states[i - 1], states[i], double(k) / double(pieces),
                                                   between);
                        addFrame(between);
                    }
                }
                view.waypointFrames.push_back(static_cast<std::uint32_t>(view.frameCount()));
                addFrame(states[i]);
            }
            context.space->freeState(between);
            if (!invalid.empty())
                view.notes.push_back(
                    std::to_string(invalid.size()) + " of " + std::to_string(view.frameCount()) +
                    " path frames are invalid (first at frame " + std::to_string(invalid.front()) +
                    (firstReason ? ": " + *firstReason : std::string()) + ")");
            view.invalidFrames = std::move(invalid);
        }

        void addCounters(PlanViewData& view, const std::map<std::string, std::string>& properties)
        {
            // Only counts: times differ between runs of the same plan.
            for (const auto& [key, value] : properties)
            {
                const std::size_t space = key.rfind(' ');
                if (space != std::string::npos && key.substr(space + 1) == "INTEGER")
                    view.counters.emplace_back(key.substr(0, space), value);
            }
        }
    }  // namespace

    PlanViewData makePlanView(const ProblemContext& context, const ob::Planner& planner,
                              const PlanResultView& result, const PlanViewOptions& options)
    {
        const int endEffector = endEffectorIndex(context, options.endEffectorLink);
        ViewKinematics kinematics(context);
        PlanViewData view = sceneView(context, kinematics, endEffector);
        view.planner = planner.getName();
        view.status = result.status;
        view.solved = result.exact && result.path != nullptr;
        if (result.path != nullptr)
        {
            std::vector<const ob::State*> states;
            for (std::size_t i = 0; i < result.path->getStateCount(); ++i)
                states.push_back(result.path->getState(static_cast<unsigned int>(i)));
            addPath(view, context, kinematics, endEffector, states, options);
            if (!result.exact)
                view.notes.insert(view.notes.begin(),
                                  "approximate path: it does not reach the goal (" + result.status + ")");
        }
        else
            view.notes.insert(view.notes.begin(), "no path: " + result.status);

        ob::PlannerData data(context.si);
        planner.getPlannerData(data);
        addCounters(view, data.properties);
        view.search = readSearchLayers(context, planner, data, endEffector);
        return view;
    }

    PlanViewData makeSavedPlanView(const ProblemContext& context, const std::string& planJsonFile,
                                   const PlanViewOptions& options)
    {
        const SavedPlan plan = readSavedPlan(planJsonFile, context);
        const int endEffector = endEffectorIndex(context, options.endEffectorLink);
        ViewKinematics kinematics(context);
        PlanViewData view = sceneView(context, kinematics, endEffector);
        view.planner = plan.planner;
        view.status = plan.status;
        view.solved = plan.exact && !plan.states.empty();
        addCounters(view, plan.counters);
        std::vector<const ob::State*> states;
        for (const auto& s : plan.states)
            states.push_back(s.get());
        addPath(view, context, kinematics, endEffector, states, options);
        if (plan.states.empty())
            view.notes.insert(view.notes.begin(), "no path: " + plan.status);
        view.notes.push_back("from the saved plan " + fileName(planJsonFile) +
                             ": no search layers (the file holds the path and counters only)");
        return view;
    }
}  // namespace ompl_mgs
