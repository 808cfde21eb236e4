#include <ompl_mgs/scene/SolidPrimitive.h>

namespace ompl_mgs
{
    const char* SolidPrimitive::typeName(Type type)
    {
        switch (type)
        {
            case Type::Box:
                return "box";
            case Type::Sphere:
                return "sphere";
            case Type::Cylinder:
                return "cylinder";
            case Type::Cone:
                return "cone";
        }
        return "unknown";
    }

    std::optional<SolidPrimitive::Type> SolidPrimitive::typeFromName(const std::string& name)
    {
        for (const Type type : {Type::Box, Type::Sphere, Type::Cylinder, Type::Cone})
        {
            const std::string lower = typeName(type);
            std::string upper = lower;
            for (char& c : upper)
                c = static_cast<char>(c - 'a' + 'A');
            if (name == lower || name == upper)
                return type;
        }
        return std::nullopt;
    }

    std::size_t SolidPrimitive::dimensionCount(Type type)
    {
        switch (type)
        {
            case Type::Box:
                return 3;
            case Type::Sphere:
                return 1;
            case Type::Cylinder:
            case Type::Cone:
                return 2;
        }
        return 0;
    }
}  // namespace ompl_mgs
