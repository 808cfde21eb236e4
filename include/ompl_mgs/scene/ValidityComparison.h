#pragma once
// A differential test of two ways of checking one problem: the same states (uniform in the joint limits,
// and near-contact states found by bisecting between a valid and an invalid state of the reference) and
// the same straight motions through both, counting where they disagree. Used by test_scene and by
// tool_validity_diff (the 10^6-state runs, docs/scene.md).

#include <ompl_mgs/scene/ProblemContext.h>

#include <cstdint>
#include <string>
#include <vector>

namespace ompl_mgs
{
    struct ComparisonSettings
    {
        std::size_t randomStates{1000};
        /// States near the reference's contact boundary: each bisection gives one boundary state and
        /// states offset from it by 1e-6 .. 1e-2 rad along the bisection's line.
        std::size_t nearStates{1000};
        std::size_t motions{200};  ///< from random valid states, at most maxMotion rad long
        double maxMotion{0.5};
        std::uint32_t seed{1};
    };

    struct ComparisonResult
    {
        std::size_t states{0}, nearStates{0}, referenceValid{0};
        std::size_t disagreements{0};
        /// Of them, states within 1e-7 rad of a change of the reference's own answer (contacts closer than
        /// FCL's tolerance), listed apart.
        std::size_t toleranceDisagreements{0};
        std::size_t motions{0}, referenceValidMotions{0};
        /// Sampled motions of the candidate that disagree with the reference's motion check.
        std::size_t motionDisagreements{0};
        /// Certified motions of the candidate that are valid where the reference's sampled check is not
        /// (must be 0: certified is stricter), and how many certified motions were valid.
        std::size_t certifiedButInvalid{0}, certifiedValid{0};
        std::vector<std::string> examples;  ///< the first few disagreements, as positions

        ComparisonResult& operator+=(const ComparisonResult& other);
    };

    /// reference and candidate must be the same problem (robot, scene, group, padding), checked two ways;
    /// the reference's motions use its own si (for plain FCL: OMPL's DiscreteMotionValidator), the
    /// candidate's sampled and certified motion validators are made here on its checker.
    ComparisonResult compareValidity(const ProblemContext& reference, const ProblemContext& candidate,
                                     const ComparisonSettings& settings);
}  // namespace ompl_mgs
