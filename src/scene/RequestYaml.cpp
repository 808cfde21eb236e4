#include <ompl_mgs/InputError.h>
#include <ompl_mgs/scene/RequestYaml.h>

#include <fstream>

#include "YamlField.h"
#include "YamlGeometry.h"

namespace ompl_mgs
{
    namespace
    {
        std::string frameOf(const YamlField& stamped)
        {
            if (!stamped.has("header"))
                return "";
            const YamlField header = stamped.required("header");
            return header.has("frame_id") ? header.required("frame_id").text() : "";
        }

        double optionalNonNegative(const YamlField& field, const char* key, double fallback)
        {
            if (!field.has(key))
                return fallback;
            const YamlField value = field.required(key);
            const double number = value.number();
            if (number < 0.0)
                value.fail("must not be negative");
            return number;
        }

        JointConstraint readJointConstraint(const YamlField& field)
        {
            field.requireMap();
            JointConstraint constraint;
            const YamlField name = field.required("joint_name");
            constraint.jointName = name.text();
            if (constraint.jointName.empty())
                name.fail("empty joint name");
            constraint.position = field.required("position").number();
            constraint.toleranceAbove = optionalNonNegative(field, "tolerance_above", 0.0);
            constraint.toleranceBelow = optionalNonNegative(field, "tolerance_below", 0.0);
            constraint.weight = optionalNonNegative(field, "weight", 1.0);
            return constraint;
        }

        PositionConstraint readPositionConstraint(const YamlField& field)
        {
            field.requireMap();
            PositionConstraint constraint;
            constraint.frameId = frameOf(field);
            constraint.linkName = field.required("link_name").text();
            if (field.has("target_point_offset"))
                constraint.targetPointOffset = readVector3(field.required("target_point_offset"));
            const YamlField region = field.required("constraint_region");
            const YamlField primitives = region.required("primitives");
            if (primitives.size() == 0)
                primitives.fail("a position constraint needs at least one region primitive");
            for (std::size_t i = 0; i < primitives.size(); ++i)
                constraint.regionPrimitives.push_back(readSolidPrimitive(primitives.element(i)));
            constraint.regionPoses = readPoses(region.required("primitive_poses"),
                                               constraint.regionPrimitives.size(), "primitives");
            constraint.weight = optionalNonNegative(field, "weight", 1.0);
            return constraint;
        }

        OrientationConstraint readOrientationConstraint(const YamlField& field)
        {
            field.requireMap();
            OrientationConstraint constraint;
            constraint.frameId = frameOf(field);
            constraint.linkName = field.required("link_name").text();
            constraint.orientation = readQuaternion(field.required("orientation"));
            constraint.absoluteXAxisTolerance = optionalNonNegative(field, "absolute_x_axis_tolerance", 0.0);
            constraint.absoluteYAxisTolerance = optionalNonNegative(field, "absolute_y_axis_tolerance", 0.0);
            constraint.absoluteZAxisTolerance = optionalNonNegative(field, "absolute_z_axis_tolerance", 0.0);
            constraint.weight = optionalNonNegative(field, "weight", 1.0);
            return constraint;
        }

        GoalConstraints readGoal(const YamlField& field)
        {
            field.requireMap();
            GoalConstraints goal;
            if (field.has("name"))
                goal.name = field.required("name").text();
            if (field.has("joint_constraints"))
            {
                const YamlField list = field.required("joint_constraints");
                for (std::size_t i = 0; i < list.size(); ++i)
                    goal.jointConstraints.push_back(readJointConstraint(list.element(i)));
            }
            if (field.has("position_constraints"))
            {
                const YamlField list = field.required("position_constraints");
                for (std::size_t i = 0; i < list.size(); ++i)
                    goal.positionConstraints.push_back(readPositionConstraint(list.element(i)));
            }
            if (field.has("orientation_constraints"))
            {
                const YamlField list = field.required("orientation_constraints");
                for (std::size_t i = 0; i < list.size(); ++i)
                    goal.orientationConstraints.push_back(readOrientationConstraint(list.element(i)));
            }
            if (goal.jointConstraints.empty() && goal.positionConstraints.empty() &&
                goal.orientationConstraints.empty())
                field.fail("a goal needs joint constraints or position/orientation constraints");
            return goal;
        }

        MotionPlanRequest readRequest(const YamlField& root)
        {
            if (root.isNull())
                root.fail("empty request file");
            root.requireMap();
            MotionPlanRequest request;
            if (root.has("group_name"))
                request.groupName = root.required("group_name").text();
            if (root.has("start_state"))
            {
                const YamlField start = root.required("start_state");
                if (start.has("joint_state"))
                    request.startState = readJointState(start.required("joint_state"));
            }
            if (root.has("goal_constraints"))
            {
                const YamlField goals = root.required("goal_constraints");
                for (std::size_t i = 0; i < goals.size(); ++i)
                    request.goals.push_back(readGoal(goals.element(i)));
            }
            request.allowedPlanningTime = optionalNonNegative(root, "allowed_planning_time", 0.0);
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

        void emitPositionConstraint(YAML::Emitter& out, const PositionConstraint& c)
        {
            out << YAML::BeginMap;
            out << YAML::Key << "header" << YAML::Value;
            emitHeader(out, c.frameId);
            out << YAML::Key << "link_name" << YAML::Value << c.linkName;
            out << YAML::Key << "target_point_offset" << YAML::Value;
            emitVector3(out, c.targetPointOffset);
            out << YAML::Key << "constraint_region" << YAML::Value << YAML::BeginMap;
            out << YAML::Key << "primitives" << YAML::Value << YAML::BeginSeq;
            for (const SolidPrimitive& p : c.regionPrimitives)
                emitSolidPrimitive(out, p);
            out << YAML::EndSeq;
            out << YAML::Key << "primitive_poses" << YAML::Value << YAML::BeginSeq;
            for (const Pose& p : c.regionPoses)
                emitPose(out, p);
            out << YAML::EndSeq;
            out << YAML::EndMap;
            out << YAML::Key << "weight" << YAML::Value;
            emitNumber(out, c.weight);
            out << YAML::EndMap;
        }

        void emitOrientationConstraint(YAML::Emitter& out, const OrientationConstraint& c)
        {
            out << YAML::BeginMap;
            out << YAML::Key << "header" << YAML::Value;
            emitHeader(out, c.frameId);
            out << YAML::Key << "link_name" << YAML::Value << c.linkName;
            out << YAML::Key << "orientation" << YAML::Value;
            emitQuaternion(out, c.orientation);
            out << YAML::Key << "absolute_x_axis_tolerance" << YAML::Value;
            emitNumber(out, c.absoluteXAxisTolerance);
            out << YAML::Key << "absolute_y_axis_tolerance" << YAML::Value;
            emitNumber(out, c.absoluteYAxisTolerance);
            out << YAML::Key << "absolute_z_axis_tolerance" << YAML::Value;
            emitNumber(out, c.absoluteZAxisTolerance);
            out << YAML::Key << "weight" << YAML::Value;
            emitNumber(out, c.weight);
            out << YAML::EndMap;
        }

        void emitGoal(YAML::Emitter& out, const GoalConstraints& goal)
        {
            out << YAML::BeginMap;
            out << YAML::Key << "name" << YAML::Value << goal.name;
            out << YAML::Key << "joint_constraints" << YAML::Value << YAML::BeginSeq;
            for (const JointConstraint& c : goal.jointConstraints)
            {
                out << YAML::BeginMap;
                out << YAML::Key << "joint_name" << YAML::Value << c.jointName;
                out << YAML::Key << "position" << YAML::Value;
                emitNumber(out, c.position);
                out << YAML::Key << "tolerance_above" << YAML::Value;
                emitNumber(out, c.toleranceAbove);
                out << YAML::Key << "tolerance_below" << YAML::Value;
                emitNumber(out, c.toleranceBelow);
                out << YAML::Key << "weight" << YAML::Value;
                emitNumber(out, c.weight);
                out << YAML::EndMap;
            }
            out << YAML::EndSeq;
            out << YAML::Key << "position_constraints" << YAML::Value << YAML::BeginSeq;
            for (const PositionConstraint& c : goal.positionConstraints)
                emitPositionConstraint(out, c);
            out << YAML::EndSeq;
            out << YAML::Key << "orientation_constraints" << YAML::Value << YAML::BeginSeq;
            for (const OrientationConstraint& c : goal.orientationConstraints)
                emitOrientationConstraint(out, c);
            out << YAML::EndSeq;
            out << YAML::EndMap;
        }
    }  // namespace

    MotionPlanRequest readMotionPlanRequest(const std::string& path)
    {
        return readRequest(YamlField::loadFile(path));
    }

    MotionPlanRequest parseMotionPlanRequest(const std::string& text, const std::string& source)
    {
        return readRequest(YamlField::parseText(text, source));
    }

    std::string motionPlanRequestToYaml(const MotionPlanRequest& request)
    {
        YAML::Emitter out;
        out << YAML::BeginMap;
        out << YAML::Key << "group_name" << YAML::Value << request.groupName;
        out << YAML::Key << "start_state" << YAML::Value << YAML::BeginMap;
        out << YAML::Key << "joint_state" << YAML::Value;
        emitJointState(out, request.startState);
        out << YAML::EndMap;
        out << YAML::Key << "goal_constraints" << YAML::Value << YAML::BeginSeq;
        for (const GoalConstraints& goal : request.goals)
            emitGoal(out, goal);
        out << YAML::EndSeq;
        out << YAML::Key << "allowed_planning_time" << YAML::Value;
        emitNumber(out, request.allowedPlanningTime);
        out << YAML::Key << "planner_id" << YAML::Value << request.plannerId;
        out << YAML::Key << "num_planning_attempts" << YAML::Value << request.numPlanningAttempts;
        out << YAML::EndMap;
        return std::string(out.c_str()) + "\n";
    }

    void writeMotionPlanRequest(const MotionPlanRequest& request, const std::string& path)
    {
        const std::string text = motionPlanRequestToYaml(request);
        std::ofstream file(path, std::ios::binary);
        if (!file || !(file << text) || !file.flush())
            throw InputError(path, "cannot write file");
    }
}  // namespace ompl_mgs
