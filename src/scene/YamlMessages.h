#pragma once
// Private to the scene module: the message-level pieces scene and request files share (whole documents,
// stamped frames, robot states, lists of records), so both formats read and write them one way.

#include <ompl_mgs/scene/JointState.h>
#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <string>
#include <vector>

#include "YamlField.h"

namespace ompl_mgs
{
    /// The top level of a file: a map. @throws InputError "empty <kind> file" or when not a map
    void requireDocumentMap(const YamlField& root, const char* kind);

    /// header.frame_id of a stamped message; "" when either is absent.
    std::string readFrameId(const YamlField& stamped);

    /// The text under key. @throws InputError(problem) when it is empty (and when missing or not text)
    std::string readNonEmptyText(const YamlField& parent, const char* key, const char* problem);

    /// The joint_state of the RobotState under key (empty when the key or joint_state is absent).
    JointState readRobotState(const YamlField& parent, const char* key);

    /// A non-negative number under key, fallback when absent. @throws InputError when negative
    double readNonNegative(const YamlField& parent, const char* key, double fallback);

    /// read(element) for every element of a list, in order.
    template <typename Read>
    auto readEach(const YamlField& list, Read read) -> std::vector<decltype(read(list))>
    {
        std::vector<decltype(read(list))> values;
        const std::size_t count = list.size();
        values.reserve(count);
        for (std::size_t i = 0; i < count; ++i)
            values.push_back(read(list.element(i)));
        return values;
    }

    /// readEach over the list under key; empty when the key is absent or null.
    template <typename Read>
    auto readOptionalList(const YamlField& parent, const char* key, Read read)
        -> std::vector<decltype(read(parent))>
    {
        if (!parent.has(key))
            return {};
        return readEach(parent.required(key), read);
    }

    /// Starts the value of key in the map being emitted.
    inline void emitKey(YAML::Emitter& out, const char* key)
    {
        out << YAML::Key << key << YAML::Value;
    }

    /// key: text (quoted by the emitter where YAML needs it).
    inline void emitTextField(YAML::Emitter& out, const char* key, const std::string& text)
    {
        emitKey(out, key);
        out << text;
    }

    /// key: value, the number written so that it reads back exactly.
    void emitNumberField(YAML::Emitter& out, const char* key, double value);

    /// key: {joint_state: ...} (a RobotState holding only joint positions).
    void emitRobotState(YAML::Emitter& out, const char* key, const JointState& state);

    /// key: [emit(item) for every item].
    template <typename T, typename Emit>
    void emitList(YAML::Emitter& out, const char* key, const std::vector<T>& items, Emit emit)
    {
        emitKey(out, key);
        out << YAML::BeginSeq;
        for (const T& item : items)
            emit(out, item);
        out << YAML::EndSeq;
    }

    /// The emitted document as file text (ending in a newline).
    std::string documentText(const YAML::Emitter& out);

    /// Writes text to path. @throws InputError(path, "cannot write file")
    void writeTextFile(const std::string& path, const std::string& text);
}  // namespace ompl_mgs
