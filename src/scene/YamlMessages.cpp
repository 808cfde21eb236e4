#include "YamlMessages.h"

#include <ompl_mgs/InputError.h>

#include <fstream>

#include "YamlGeometry.h"

namespace ompl_mgs
{
    void requireDocumentMap(const YamlField& root, const char* kind)
    {
        if (root.isNull())
            root.fail(std::string("empty ") + kind + " file");
        root.requireMap();
    }

    std::string readFrameId(const YamlField& stamped)
    {
        if (!stamped.has("header"))
            return "";
        const YamlField header = stamped.required("header");
        return header.has("frame_id") ? header.required("frame_id").text() : "";
    }

    std::string readNonEmptyText(const YamlField& parent, const char* key, const char* problem)
    {
        const YamlField field = parent.required(key);
        std::string text = field.text();
        if (text.empty())
            field.fail(problem);
        return text;
    }

    JointState readRobotState(const YamlField& parent, const char* key)
    {
        if (!parent.has(key))
            return JointState();
        const YamlField robotState = parent.required(key);
        if (!robotState.has("joint_state"))
            return JointState();
        return readJointState(robotState.required("joint_state"));
    }

    double readNonNegative(const YamlField& parent, const char* key, double fallback)
    {
        if (!parent.has(key))
            return fallback;
        const YamlField value = parent.required(key);
        const double number = value.number();
        if (number < 0.0)
            value.fail("must not be negative");
        return number;
    }

    void emitNumberField(YAML::Emitter& out, const char* key, double value)
    {
        emitKey(out, key);
        emitNumber(out, value);
    }

    void emitRobotState(YAML::Emitter& out, const char* key, const JointState& state)
    {
        emitKey(out, key);
        out << YAML::BeginMap;
        emitKey(out, "joint_state");
        emitJointState(out, state);
        out << YAML::EndMap;
    }

    std::string documentText(const YAML::Emitter& out)
    {
        return std::string(out.c_str()) + "\n";
    }

    void writeTextFile(const std::string& path, const std::string& text)
    {
        std::ofstream file(path, std::ios::binary);
        if (!file || !(file << text) || !file.flush())
            throw InputError(path, "cannot write file");
    }
}  // namespace ompl_mgs
