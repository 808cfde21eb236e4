#pragma once
// A MoveIt shape_msgs/SolidPrimitive: a box, sphere, cylinder or cone and its dimensions.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace ompl_mgs
{
    struct SolidPrimitive
    {
        /// The numbers are MoveIt's (BOX = 1 ... CONE = 4), so files that store the type as a number read
        /// too.
        enum class Type
        {
            Box = 1,
            Sphere = 2,
            Cylinder = 3,
            Cone = 4
        };

        Type type{Type::Box};
        /// Box: x, y, z (full lengths). Sphere: radius. Cylinder and cone: height, radius (MoveIt's order).
        std::vector<double> dimensions;

        bool operator==(const SolidPrimitive& other) const
        {
            return type == other.type && dimensions == other.dimensions;
        }
        bool operator!=(const SolidPrimitive& other) const { return !(*this == other); }

        /// "box", "sphere", "cylinder", "cone"
        static const char* typeName(Type type);
        /// Accepts the lower- or upper-case names; nullopt for anything else.
        static std::optional<Type> typeFromName(const std::string& name);
        /// How many dimensions the type needs (3 for a box, 1 for a sphere, 2 otherwise).
        static std::size_t dimensionCount(Type type);
    };
}  // namespace ompl_mgs
