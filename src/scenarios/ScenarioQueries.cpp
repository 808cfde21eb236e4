#include <ompl_mgs/InputError.h>
#include <ompl_mgs/scenarios/ScenarioInverseKinematics.h>
#include <ompl_mgs/scenarios/ScenarioQueries.h>
#include <ompl_mgs/scene/ProblemContext.h>
#include <ompl_mgs/scene/RequestYaml.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

namespace ompl_mgs
{
    namespace
    {

        /// Joint values are written with 6 decimals; the configurations checked are the rounded ones.
        double roundJoint(double v)
        {
            const double r = std::round(v * 1e6) / 1e6;
            return r == 0.0 ? 0.0 : r;
        }

        double roundTo(double v, double scale)
        {
            const double r = std::round(v * scale) / scale;
            return r == 0.0 ? 0.0 : r;
        }

        /// The tool frame whose z axis is approach, turned by yaw about the world z axis and by roll about
        /// its own z axis. The x axis starts as the projection of the world z (or x, for vertical
        /// approaches).
        Eigen::Matrix3d toolOrientation(const Eigen::Vector3d& approach, double yaw, double roll)
        {
            const Eigen::Vector3d z = approach.normalized();
            const Eigen::Vector3d hint =
                std::fabs(z.z()) > 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitZ();
            const Eigen::Vector3d x = (hint - hint.dot(z) * z).normalized();
            Eigen::Matrix3d frame;
            frame.col(0) = x;
            frame.col(1) = z.cross(x);
            frame.col(2) = z;
            return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * frame *
                   Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        }

        int requireVariable(const RobotModel& model, const std::string& name)
        {
            const int v = model.variableIndex(name);
            if (v < 0)
                throw InputError("scenario robot " + model.name(), "has no joint variable '" + name + "'");
            return v;
        }

        void apply(const RobotModel& model, const std::vector<std::pair<std::string, double>>& values,
                   std::vector<double>& positions)
        {
            for (const auto& [name, value] : values)
                positions[static_cast<std::size_t>(requireVariable(model, name))] = value;
        }

        JointState fullJointState(const RobotModel& model, const std::vector<double>& positions)
        {
            JointState state;
            state.names = model.variableNames();
            state.positions = positions;
            return state;
        }

        std::string problemName(const std::string& scenario, std::uint32_t index)
        {
            char buffer[16];
            std::snprintf(buffer, sizeof buffer, "%04u", static_cast<unsigned>(index));
            return scenario + "_" + buffer;
        }
    }  // namespace

    /// The per-call state of one problem draw.
    struct ScenarioQueryGenerator::Impl
    {
        const ScenarioQueryGenerator& owner;
        const RobotModel& model;
        const PlanningGroup& group;
        ScenarioRandom& random;
        const ScenarioInverseKinematics* ik;  ///< null for the navigation domain
        std::vector<double> ready;
        std::vector<double> tucked;
        std::vector<int> armVariables;  ///< group variables that are not base variables
        std::vector<int> baseVariables;
        /// The checker with the clearance as padding; null without a clearance requirement.
        const RobotValidityChecker* clearanceChecker;
        int& clearanceRejections;

        /// Valid, and clear by the required clearance.
        bool accept(const RobotValidityChecker& checker, const std::vector<double>& q) const
        {
            if (!checker.isValidFull(q.data()))
                return false;
            if (clearanceChecker == nullptr || clearanceChecker->isValidFull(q.data()))
                return true;
            ++clearanceRejections;
            return false;
        }

        /// Clamps into the limits and rounds to the written precision.
        void finish(std::vector<double>& q) const
        {
            for (std::size_t v = 0; v < q.size(); ++v)
            {
                double value = roundJoint(q[v]);
                if (model.variableBounded(v))
                    value = std::clamp(value, model.variableLower(v), model.variableUpper(v));
                q[v] = value;
            }
        }

        std::vector<double> seedFor(const ScenarioEndpoint& endpoint, const Eigen::Vector3d& target,
                                    int seedNumber) const
        {
            std::vector<double> q = ready;
            const double noise = seedNumber == 0 ? 0.0 : owner.settings_.seedNoise;
            for (const int v : armVariables)
                q[static_cast<std::size_t>(v)] += random.uniform(-noise, noise);
            if (!baseVariables.empty())
            {
                // The base stands back from the target along baseDirection, facing it.
                const Eigen::Vector2d direction = endpoint.baseDirection.normalized();
                const Eigen::Vector2d side(-direction.y(), direction.x());
                const double standoff = random.uniform(endpoint.standoffMin, endpoint.standoffMax);
                const double shift = random.uniform(-endpoint.lateral, endpoint.lateral);
                const Eigen::Vector2d base = target.head<2>() + standoff * direction + shift * side;
                q[static_cast<std::size_t>(baseVariables[0])] = base.x();
                q[static_cast<std::size_t>(baseVariables[1])] = base.y();
                q[static_cast<std::size_t>(baseVariables[2])] =
                    std::atan2(-direction.y(), -direction.x()) + random.uniform(-0.3, 0.3);
            }
            return q;
        }

        std::optional<std::vector<double>> drawEndpoint(const ScenarioEndpoint& endpoint,
                                                        const RobotValidityChecker& checker) const
        {
            if (endpoint.regions.empty())
                return std::nullopt;
            const ScenarioQuerySettings& s = owner.settings_;
            for (int attempt = 0; attempt < s.endpointAttempts; ++attempt)
            {
                const ScenarioBox& region = endpoint.regions[static_cast<std::size_t>(
                    random.integer(0, static_cast<int>(endpoint.regions.size()) - 1))];
                const Eigen::Vector3d point = region.sample(random);
                if (endpoint.kind == ScenarioEndpoint::Kind::Tucked)
                {
                    std::vector<double> q = tucked;
                    q[static_cast<std::size_t>(baseVariables[0])] = point.x();
                    q[static_cast<std::size_t>(baseVariables[1])] = point.y();
                    q[static_cast<std::size_t>(baseVariables[2])] =
                        endpoint.baseYaw + random.uniform(-endpoint.baseYawJitter, endpoint.baseYawJitter);
                    finish(q);
                    if (accept(checker, q))
                        return q;
                    continue;
                }
                const double yaw = random.uniform(-endpoint.yawJitter, endpoint.yawJitter);
                const double roll = random.uniform(-endpoint.rollJitter, endpoint.rollJitter);
                Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
                target.linear() = toolOrientation(endpoint.approach, yaw, roll);
                target.translation() = point;
                for (int seed = 0; seed < s.seedsPerTarget; ++seed)
                {
                    std::vector<double> q = seedFor(endpoint, point, seed);
                    if (!ik->solve(target, q))
                        continue;
                    finish(q);
                    if (accept(checker, q))
                        return q;
                }
            }
            return std::nullopt;
        }
    };

    ScenarioQueryGenerator::ScenarioQueryGenerator(const std::string& scenario,
                                                   std::shared_ptr<const RobotModel> model,
                                                   ScenarioQuerySettings settings)
        : scenario_(scenario), model_(std::move(model)), settings_(settings)
    {
        if (!(settings_.clearance >= 0.0) || !std::isfinite(settings_.clearance))
            throw InputError("clearance", "must be a finite number of metres >= 0, got " +
                                              std::to_string(settings_.clearance));
        // Validates the name and tells the robot.
        ScenarioRandom probe(0, scenarioStream(scenario), 0);
        const ScenarioEnvironment env = makeScenarioEnvironment(scenario, probe);
        info_ = scenarioRobotInfo(env.robot);
        model_->group(env.group);  // throws InputError naming the group
        if (model_->linkIndex(info_.endEffectorLink) < 0)
            throw InputError("scenario " + scenario,
                             "robot " + model_->name() + " has no link '" + info_.endEffectorLink + "'");
        for (const std::string& name : info_.baseVariables)
            requireVariable(*model_, name);
    }

    ScenarioProblem ScenarioQueryGenerator::generate(std::uint32_t seed, std::uint32_t index) const
    {
        ScenarioRandom random(seed, scenarioStream(scenario_), index);
        const RobotModel& model = *model_;

        std::vector<double> ready = model.defaultPositions();
        apply(model, info_.readyPositions, ready);
        std::vector<double> tucked = ready;
        apply(model, info_.tuckedPositions, tucked);
        std::vector<int> baseVariables;
        for (const std::string& name : info_.baseVariables)
            baseVariables.push_back(model.variableIndex(name));

        int clearanceRejections = 0;
        for (int draw = 1; draw <= settings_.environmentAttempts; ++draw)
        {
            ScenarioEnvironment env = makeScenarioEnvironment(scenario_, random);
            env.scene.name = problemName(scenario_, index);
            const PlanningGroup& group = model.group(env.group);
            std::vector<int> arm;
            for (const int v : group.variables)
                if (std::find(baseVariables.begin(), baseVariables.end(), v) == baseVariables.end())
                    arm.push_back(v);
            std::optional<ScenarioInverseKinematics> ik;
            if (env.group != "base")
                ik.emplace(model_, group, info_.endEffectorLink);

            MotionPlanRequest request;
            request.groupName = env.group;
            request.startState =
                fullJointState(model, env.start.kind == ScenarioEndpoint::Kind::Tucked ? tucked : ready);
            request.allowedPlanningTime = settings_.allowedPlanningTime;
            const auto context =
                ProblemContext::build(model_, env.scene, env.scene.name + ".yaml", request,
                                      env.scene.name + ".request.yaml", "", PackageResolver());

            // The same query with the clearance as link padding (the padded links are the group's).
            std::optional<RobotValidityChecker> clearanceChecker;
            if (settings_.clearance > 0.0)
                clearanceChecker.emplace(context->si, model_, group, context->world, context->startPositions,
                                         settings_.clearance);
            const Impl impl{*this,
                            model,
                            group,
                            random,
                            ik ? &*ik : nullptr,
                            ready,
                            tucked,
                            arm,
                            baseVariables,
                            clearanceChecker ? &*clearanceChecker : nullptr,
                            clearanceRejections};
            const std::optional<std::vector<double>> start = impl.drawEndpoint(env.start, *context->checker);
            if (!start)
                continue;
            const std::optional<std::vector<double>> goal = impl.drawEndpoint(env.goal, *context->checker);
            if (!goal)
                continue;
            const ScenarioInverseKinematics poseOf(model_, group, info_.endEffectorLink);
            const Eigen::Isometry3d startPose = poseOf.linkPose(*start);
            const Eigen::Isometry3d goalPose = poseOf.linkPose(*goal);
            if ((startPose.translation() - goalPose.translation()).norm() < env.minimumSeparation)
                continue;

            ScenarioProblem problem;
            problem.scenario = scenario_;
            problem.index = index;
            problem.scene = env.scene;
            problem.start = *start;
            problem.goal = *goal;
            problem.environmentsDrawn = draw;
            problem.clearanceRejections = clearanceRejections;

            MotionPlanRequest jointRequest = request;
            jointRequest.startState = fullJointState(model, *start);
            GoalConstraints jointGoal;
            for (const int v : group.variables)
            {
                JointConstraint c;
                c.jointName = model.variableNames()[static_cast<std::size_t>(v)];
                c.position = (*goal)[static_cast<std::size_t>(v)];
                c.toleranceAbove = settings_.jointTolerance;
                c.toleranceBelow = settings_.jointTolerance;
                jointGoal.jointConstraints.push_back(c);
            }
            jointRequest.goals.push_back(jointGoal);
            problem.jointRequest = jointRequest;

            if (ik)
            {
                MotionPlanRequest poseRequest = request;
                poseRequest.startState = jointRequest.startState;
                GoalConstraints poseGoal;
                PositionConstraint position;
                position.frameId = info_.planningFrame;
                position.linkName = info_.endEffectorLink;
                SolidPrimitive sphere;
                sphere.type = SolidPrimitive::Type::Sphere;
                sphere.dimensions = {settings_.positionTolerance};
                position.regionPrimitives.push_back(sphere);
                // Pose numbers are rounded (1 um, 1e-9) so the last bits of FK never reach the files.
                Pose center;
                for (int k = 0; k < 3; ++k)
                    center.position[k] = roundTo(goalPose.translation()[k], 1e6);
                position.regionPoses.push_back(center);
                poseGoal.positionConstraints.push_back(position);
                OrientationConstraint orientation;
                orientation.frameId = info_.planningFrame;
                orientation.linkName = info_.endEffectorLink;
                Eigen::Quaterniond q = Eigen::Quaterniond(goalPose.linear()).normalized();
                if (q.w() < 0.0)
                    q.coeffs() = -q.coeffs();
                for (int k = 0; k < 4; ++k)
                    q.coeffs()[k] = roundTo(q.coeffs()[k], 1e9);
                orientation.orientation = q;
                orientation.absoluteXAxisTolerance = settings_.orientationTolerance;
                orientation.absoluteYAxisTolerance = settings_.orientationTolerance;
                orientation.absoluteZAxisTolerance = settings_.orientationTolerance;
                poseGoal.orientationConstraints.push_back(orientation);
                poseRequest.goals.push_back(poseGoal);
                // Kept as the files give it back (the reader normalises the quaternion).
                problem.poseRequest = parseMotionPlanRequest(motionPlanRequestToYaml(poseRequest),
                                                             problem.scene.name + " pose request");
            }
            return problem;
        }
        throw InputError(
            "scenario " + scenario_ + " problem " + std::to_string(index),
            "no valid start and goal in " + std::to_string(settings_.environmentAttempts) + " environments");
    }
}  // namespace ompl_mgs
