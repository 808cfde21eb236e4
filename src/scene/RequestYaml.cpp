#include <ompl_mgs/InputError.h>
#include <ompl_mgs/InputLimits.h>
#include <ompl_mgs/scene/RequestYaml.h>

#include "YamlField.h"
#include "YamlGeometry.h"
#include "YamlMessages.h"

namespace ompl_mgs
{
    namespace
    {
        /// The frame and link a position or orientation constraint is stated for (emitStampedLink's inverse).
        void readStampedLink(const YamlField& field, std::string& frameId, std::string& linkName)
        {
            frameId = readFrameId(field);
            linkName = field.required("link_name").text();
        }

        JointConstraint readJointConstraint(const YamlField& field)
        {
            field.requireMap();
            JointConstraint constraint;
            constraint.jointName = readNonEmptyText(field, "joint_name", "empty joint name");
            constraint.position = field.required("position").number();
            constraint.toleranceAbove = readNonNegative(field, "tolerance_above", 0.0);
            constraint.toleranceBelow = readNonNegative(field, "tolerance_below", 0.0);
            constraint.weight = readNonNegative(field, "weight", 1.0);
            return constraint;
        }

        PositionConstraint readPositionConstraint(const YamlField& field)
        {
            field.requireMap();
            PositionConstraint constraint;
            readStampedLink(field, constraint.frameId, constraint.linkName);
            if (field.has("target_point_offset"))
                constraint.targetPointOffset = readVector3(field.required("target_point_offset"));
            const YamlField region = field.required("constraint_region");
            const YamlField primitives = region.required("primitives");
            if (primitives.size() == 0)
                primitives.fail("a position constraint needs at least one region primitive");
            constraint.regionPrimitives = readEach(primitives, readSolidPrimitive);
            constraint.regionPoses = readPoses(region.required("primitive_poses"),
                                               constraint.regionPrimitives.size(), "primitives");
            constraint.weight = readNonNegative(field, "weight", 1.0);
            return constraint;
        }

        OrientationConstraint readOrientationConstraint(const YamlField& field)
        {
            field.requireMap();
            OrientationConstraint constraint;
            readStampedLink(field, constraint.frameId, constraint.linkName);
            constraint.orientation = readQuaternion(field.required("orientation"));
            constraint.absoluteXAxisTolerance = readNonNegative(field, "absolute_x_axis_tolerance", 0.0);
            constraint.absoluteYAxisTolerance = readNonNegative(field, "absolute_y_axis_tolerance", 0.0);
            constraint.absoluteZAxisTolerance = readNonNegative(field, "absolute_z_axis_tolerance", 0.0);
            constraint.weight = readNonNegative(field, "weight", 1.0);
            return constraint;
        }

        GoalConstraints readGoal(const YamlField& field)
        {
            field.requireMap();
            GoalConstraints goal;
            if (field.has("name"))
                goal.name = field.required("name").text();
            goal.jointConstraints = readOptionalList(field, "joint_constraints", readJointConstraint);
            // Two constraints on one joint: which one was meant? (Duplicate start joints are refused too.)
            for (std::size_t j = 1; j < goal.jointConstraints.size(); ++j)
                for (std::size_t k = 0; k < j; ++k)
                    if (goal.jointConstraints[k].jointName == goal.jointConstraints[j].jointName)
                        field.required("joint_constraints")
                            .element(j)
                            .required("joint_name")
                            .fail("joint '" + goal.jointConstraints[j].jointName +
                                  "' is constrained twice (also " + "joint_constraints[" + std::to_string(k) +
                                  "])");
            goal.positionConstraints =
                readOptionalList(field, "position_constraints", readPositionConstraint);
            goal.orientationConstraints =
                readOptionalList(field, "orientation_constraints", readOrientationConstraint);
            if (goal.jointConstraints.empty() && goal.positionConstraints.empty() &&
                goal.orientationConstraints.empty())
                field.fail("a goal needs joint constraints or position/orientation constraints");
            return goal;
        }

        MotionPlanRequest readRequest(const YamlField& root)
        {
            requireDocumentMap(root, "request");
            MotionPlanRequest request;
            if (root.has("group_name"))
                request.groupName = root.required("group_name").text();
            request.startState = readRobotState(root, "start_state");
            request.goals = readOptionalList(root, "goal_constraints", readGoal);
            request.allowedPlanningTime = readNonNegative(root, "allowed_planning_time", 0.0);
            if (request.allowedPlanningTime > MAX_PLANNING_TIME)
                root.required("allowed_planning_time")
                    .fail("at most " + std::to_string(static_cast<long>(MAX_PLANNING_TIME)) + " s, got " +
                          root.required("allowed_planning_time").text());
            if (root.has("planner_id"))
                request.plannerId = root.required("planner_id").text();
            if (root.has("num_planning_attempts"))
            {
                const YamlField attempts = root.required("num_planning_attempts");
                const long long value = attempts.integer();
                if (value < 0 || value > 1000000)
                    attempts.fail("expected a count between 0 and 1000000");
                request.numPlanningAttempts = static_cast<int>(value);
            }
            return request;
        }

        void emitStampedLink(YAML::Emitter& out, const std::string& frameId, const std::string& linkName)
        {
            emitKey(out, "header");
            emitHeader(out, frameId);
            emitTextField(out, "link_name", linkName);
        }

        void emitJointConstraint(YAML::Emitter& out, const JointConstraint& c)
        {
            out << YAML::BeginMap;
            emitTextField(out, "joint_name", c.jointName);
            emitNumberField(out, "position", c.position);
            emitNumberField(out, "tolerance_above", c.toleranceAbove);
            emitNumberField(out, "tolerance_below", c.toleranceBelow);
            emitNumberField(out, "weight", c.weight);
            out << YAML::EndMap;
        }

        void emitPositionConstraint(YAML::Emitter& out, const PositionConstraint& c)
        {
            out << YAML::BeginMap;
            emitStampedLink(out, c.frameId, c.linkName);
            emitKey(out, "target_point_offset");
            emitVector3(out, c.targetPointOffset);
            emitKey(out, "constraint_region");
            out << YAML::BeginMap;
            emitList(out, "primitives", c.regionPrimitives, emitSolidPrimitive);
            emitList(out, "primitive_poses", c.regionPoses, emitPose);
            out << YAML::EndMap;
            emitNumberField(out, "weight", c.weight);
            out << YAML::EndMap;
        }

        void emitOrientationConstraint(YAML::Emitter& out, const OrientationConstraint& c)
        {
            out << YAML::BeginMap;
            emitStampedLink(out, c.frameId, c.linkName);
            emitKey(out, "orientation");
            emitQuaternion(out, c.orientation);
            emitNumberField(out, "absolute_x_axis_tolerance", c.absoluteXAxisTolerance);
            emitNumberField(out, "absolute_y_axis_tolerance", c.absoluteYAxisTolerance);
            emitNumberField(out, "absolute_z_axis_tolerance", c.absoluteZAxisTolerance);
            emitNumberField(out, "weight", c.weight);
            out << YAML::EndMap;
        }

        void emitGoal(YAML::Emitter& out, const GoalConstraints& goal)
        {
            out << YAML::BeginMap;
            emitTextField(out, "name", goal.name);
            emitList(out, "joint_constraints", goal.jointConstraints, emitJointConstraint);
            emitList(out, "position_constraints", goal.positionConstraints, emitPositionConstraint);
            emitList(out, "orientation_constraints", goal.orientationConstraints, emitOrientationConstraint);
            out << YAML::EndMap;
        }
    }  // namespace

    MotionPlanRequest readMotionPlanRequest(const std::string& path)
    {
        return readRequest(YamlField::loadFile(path, "request file"));
    }

    MotionPlanRequest parseMotionPlanRequest(const std::string& text, const std::string& source)
    {
        return readRequest(YamlField::parseText(text, source));
    }

    std::string motionPlanRequestToYaml(const MotionPlanRequest& request)
    {
        YAML::Emitter out;
        out << YAML::BeginMap;
        emitTextField(out, "group_name", request.groupName);
        emitRobotState(out, "start_state", request.startState);
        emitList(out, "goal_constraints", request.goals, emitGoal);
        emitNumberField(out, "allowed_planning_time", request.allowedPlanningTime);
        emitTextField(out, "planner_id", request.plannerId);
        emitKey(out, "num_planning_attempts");
        out << request.numPlanningAttempts;
        out << YAML::EndMap;
        return documentText(out);
    }

    void writeMotionPlanRequest(const MotionPlanRequest& request, const std::string& path)
    {
        writeTextFile(path, motionPlanRequestToYaml(request));
    }
}  // namespace ompl_mgs
