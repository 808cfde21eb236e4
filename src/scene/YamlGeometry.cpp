#include "YamlGeometry.h"

#include <cmath>
#include <set>

namespace ompl_mgs
{
    namespace
    {
        // Quaternions this close to unit length are kept as they are, so that a written file reads back to
        // exactly the same numbers; anything else is normalised.
        constexpr double unitNormTolerance = 1e-12;
        constexpr double zeroNormTolerance = 1e-9;

        template <int N>
        Eigen::Matrix<double, N, 1> readCoordinates(const YamlField& field, const char* const (&names)[N])
        {
            Eigen::Matrix<double, N, 1> values;
            if (field.isSequence())
            {
                if (field.size() != N)
                    field.fail("expected " + std::to_string(N) + " numbers, got " +
                               std::to_string(field.size()));
                for (int i = 0; i < N; ++i)
                    values[i] = field.element(i).number();
                return values;
            }
            field.requireMap();
            for (int i = 0; i < N; ++i)
                values[i] = field.required(names[i]).number();
            return values;
        }
    }  // namespace

    Eigen::Vector3d readVector3(const YamlField& field)
    {
        static constexpr const char* const names[3] = {"x", "y", "z"};
        return readCoordinates<3>(field, names);
    }

    Eigen::Quaterniond readQuaternion(const YamlField& field)
    {
        static constexpr const char* const names[4] = {"x", "y", "z", "w"};
        const Eigen::Vector4d xyzw = readCoordinates<4>(field, names);
        const double norm = xyzw.norm();
        if (!(norm > zeroNormTolerance))
            field.fail("quaternion has zero length");
        Eigen::Quaterniond q(xyzw[3], xyzw[0], xyzw[1], xyzw[2]);
        if (std::abs(norm - 1.0) > unitNormTolerance)
            q.coeffs() /= norm;
        return q;
    }

    Pose readPose(const YamlField& field)
    {
        field.requireMap();
        Pose pose;
        pose.position = readVector3(field.required("position"));
        pose.orientation = readQuaternion(field.required("orientation"));
        return pose;
    }

    SolidPrimitive readSolidPrimitive(const YamlField& field)
    {
        field.requireMap();
        SolidPrimitive primitive;
        const YamlField typeField = field.required("type");
        const std::string typeText = typeField.text();
        if (const auto byName = SolidPrimitive::typeFromName(typeText))
            primitive.type = *byName;
        else if (typeText == "1" || typeText == "2" || typeText == "3" || typeText == "4")
            primitive.type = static_cast<SolidPrimitive::Type>(typeText[0] - '0');
        else
            typeField.fail("unknown primitive type '" + typeText +
                           "' (expected box, sphere, cylinder or cone)");

        const YamlField dimensionsField = field.required("dimensions");
        primitive.dimensions = dimensionsField.numbers();
        const std::size_t needed = SolidPrimitive::dimensionCount(primitive.type);
        if (primitive.dimensions.size() != needed)
            dimensionsField.fail(std::string(SolidPrimitive::typeName(primitive.type)) + " needs " +
                                 std::to_string(needed) + (needed == 1 ? " dimension" : " dimensions") +
                                 ", got " + std::to_string(primitive.dimensions.size()));
        for (std::size_t i = 0; i < needed; ++i)
            if (!(primitive.dimensions[i] > 0.0))
                dimensionsField.element(i).fail("dimensions must be positive");
        return primitive;
    }

    std::vector<Pose> readPoses(const YamlField& field, std::size_t expectedCount, const char* shapesName)
    {
        const std::size_t count = field.size();
        if (count != expectedCount)
            field.fail("expected one pose per entry of " + std::string(shapesName) + " (" +
                       std::to_string(expectedCount) + "), got " + std::to_string(count));
        std::vector<Pose> poses;
        poses.reserve(count);
        for (std::size_t i = 0; i < count; ++i)
            poses.push_back(readPose(field.element(i)));
        return poses;
    }

    JointState readJointState(const YamlField& field)
    {
        JointState state;
        if (field.isNull())
            return state;
        field.requireMap();
        if (field.has("name"))
            state.names = field.required("name").texts();
        if (field.has("position"))
            state.positions = field.required("position").numbers();
        if (state.names.size() != state.positions.size())
            field.fail("name has " + std::to_string(state.names.size()) + " entries but position has " +
                       std::to_string(state.positions.size()));
        std::set<std::string> seen;
        for (std::size_t i = 0; i < state.names.size(); ++i)
            if (!seen.insert(state.names[i]).second)
                field.required("name").element(i).fail("joint '" + state.names[i] + "' appears twice");
        return state;
    }

    void emitNumber(YAML::Emitter& out, double value)
    {
        out << exactNumberText(value);
    }

    void emitVector3(YAML::Emitter& out, const Eigen::Vector3d& v)
    {
        out << YAML::Flow << YAML::BeginMap;
        out << YAML::Key << "x" << YAML::Value;
        emitNumber(out, v.x());
        out << YAML::Key << "y" << YAML::Value;
        emitNumber(out, v.y());
        out << YAML::Key << "z" << YAML::Value;
        emitNumber(out, v.z());
        out << YAML::EndMap;
    }

    void emitQuaternion(YAML::Emitter& out, const Eigen::Quaterniond& q)
    {
        out << YAML::Flow << YAML::BeginMap;
        out << YAML::Key << "x" << YAML::Value;
        emitNumber(out, q.x());
        out << YAML::Key << "y" << YAML::Value;
        emitNumber(out, q.y());
        out << YAML::Key << "z" << YAML::Value;
        emitNumber(out, q.z());
        out << YAML::Key << "w" << YAML::Value;
        emitNumber(out, q.w());
        out << YAML::EndMap;
    }

    void emitPose(YAML::Emitter& out, const Pose& pose)
    {
        out << YAML::BeginMap;
        out << YAML::Key << "position" << YAML::Value;
        emitVector3(out, pose.position);
        out << YAML::Key << "orientation" << YAML::Value;
        emitQuaternion(out, pose.orientation);
        out << YAML::EndMap;
    }

    void emitSolidPrimitive(YAML::Emitter& out, const SolidPrimitive& primitive)
    {
        out << YAML::BeginMap;
        out << YAML::Key << "type" << YAML::Value << SolidPrimitive::typeName(primitive.type);
        out << YAML::Key << "dimensions" << YAML::Value << YAML::Flow << YAML::BeginSeq;
        for (const double d : primitive.dimensions)
            emitNumber(out, d);
        out << YAML::EndSeq;
        out << YAML::EndMap;
    }

    void emitJointState(YAML::Emitter& out, const JointState& state)
    {
        out << YAML::BeginMap;
        out << YAML::Key << "name" << YAML::Value << YAML::Flow << YAML::BeginSeq;
        for (const std::string& name : state.names)
            out << name;
        out << YAML::EndSeq;
        out << YAML::Key << "position" << YAML::Value << YAML::Flow << YAML::BeginSeq;
        for (const double p : state.positions)
            emitNumber(out, p);
        out << YAML::EndSeq;
        out << YAML::EndMap;
    }

    void emitHeader(YAML::Emitter& out, const std::string& frameId)
    {
        out << YAML::Flow << YAML::BeginMap << YAML::Key << "frame_id" << YAML::Value << frameId
            << YAML::EndMap;
    }
}  // namespace ompl_mgs
