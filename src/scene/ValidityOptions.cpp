#include <ompl_mgs/InputError.h>
#include <ompl_mgs/scene/ValidityOptions.h>

namespace ompl_mgs
{
    std::string toString(StateCheck check)
    {
        return check == StateCheck::Covers ? "covers" : "fcl";
    }

    std::string toString(MotionCheck check)
    {
        return check == MotionCheck::Certified ? "certified" : "sampled";
    }

    StateCheck parseStateCheck(const std::string& text, const std::string& where)
    {
        if (text == "covers")
            return StateCheck::Covers;
        if (text == "fcl")
            return StateCheck::Fcl;
        throw InputError(where, "unknown state check '" + text + "' (covers or fcl)");
    }

    MotionCheck parseMotionCheck(const std::string& text, const std::string& where)
    {
        if (text == "certified")
            return MotionCheck::Certified;
        if (text == "sampled")
            return MotionCheck::Sampled;
        throw InputError(where, "unknown motion check '" + text + "' (certified or sampled)");
    }
}  // namespace ompl_mgs
