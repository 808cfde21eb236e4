#pragma once
// Joint positions by name (the part of sensor_msgs/JointState that planning uses).

#include <optional>
#include <string>
#include <vector>

namespace ompl_mgs
{
    struct JointState
    {
        std::vector<std::string> names;
        std::vector<double> positions;  ///< same length as names (the readers check it)

        bool empty() const { return names.empty(); }

        /// The position of the named joint, if the state has it.
        std::optional<double> position(const std::string& name) const
        {
            for (std::size_t i = 0; i < names.size(); ++i)
                if (names[i] == name)
                    return positions[i];
            return std::nullopt;
        }

        bool operator==(const JointState& other) const
        {
            return names == other.names && positions == other.positions;
        }
        bool operator!=(const JointState& other) const { return !(*this == other); }
    };
}  // namespace ompl_mgs
