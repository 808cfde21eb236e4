#pragma once
// How a problem's states and motions are checked (ProblemFiles::validity, docs/scene.md "Checking modes").

#include <string>

namespace ompl_mgs
{
    /// Who decides a state.
    enum class StateCheck
    {
        Covers,  ///< sphere covers and the world grid first, FCL for what they leave open (FCL's answers)
        Fcl      ///< FCL alone (the reference the cover checker is tested against)
    };

    /// What a valid motion means.
    enum class MotionCheck
    {
        Certified,  ///< every state of the straight motion is valid (clearance bounds cover the gaps)
        Sampled     ///< the states at the motion resolution are valid (OMPL's DiscreteMotionValidator)
    };

    struct ValidityOptions
    {
        StateCheck states{StateCheck::Covers};
        MotionCheck motions{MotionCheck::Certified};
    };

    /// "covers", "fcl"; "certified", "sampled".
    std::string toString(StateCheck check);
    std::string toString(MotionCheck check);
    /// @throws InputError(where, ...) naming the accepted values
    StateCheck parseStateCheck(const std::string& text, const std::string& where);
    MotionCheck parseMotionCheck(const std::string& text, const std::string& where);
}  // namespace ompl_mgs
