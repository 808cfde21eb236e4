#pragma once
// What RobotValidityChecker and RobotMotionValidator counted: how many checks each level decided.

#include <cstdint>

namespace ompl_mgs
{
    struct CheckerCounters
    {
        // State checks (isValid, isValidFull, and the states a motion check looks at).
        std::uint64_t states{0};         ///< states checked
        std::uint64_t invalidStates{0};  ///< of them invalid
        std::uint64_t byLimits{0};       ///< decided by joint limits
        std::uint64_t byStatic{0};       ///< decided by the collision among links the group cannot move
        std::uint64_t coverFree{0};      ///< valid by the covers alone (no FCL call)
        std::uint64_t coverContact{0};   ///< invalid by an inner ball's contact proof (no FCL call)
        std::uint64_t byFcl{0};     ///< needed FCL for at least one pair (all states with StateCheck::Fcl)
        std::uint64_t fclPairs{0};  ///< FCL narrow-phase pair tests of the cover checker's undecided pairs
        // Motion checks (RobotMotionValidator).
        std::uint64_t motions{0};            ///< checkMotion calls
        std::uint64_t invalidMotions{0};     ///< of them invalid
        std::uint64_t motionStates{0};       ///< states evaluated inside motion checks
        std::uint64_t certifiedSegments{0};  ///< segments proven free without looking at the states inside
        std::uint64_t finerStates{0};        ///< states between the resolution's samples (certified motions)
        std::uint64_t uncertifiable{0};      ///< motions rejected because no certificate was found in budget
        std::uint64_t exactClearances{0};    ///< FCL distances where a cover's clearance bound fell short

        CheckerCounters& operator+=(const CheckerCounters& other)
        {
            states += other.states;
            invalidStates += other.invalidStates;
            byLimits += other.byLimits;
            byStatic += other.byStatic;
            coverFree += other.coverFree;
            coverContact += other.coverContact;
            byFcl += other.byFcl;
            fclPairs += other.fclPairs;
            motions += other.motions;
            invalidMotions += other.invalidMotions;
            motionStates += other.motionStates;
            certifiedSegments += other.certifiedSegments;
            finerStates += other.finerStates;
            uncertifiable += other.uncertifiable;
            exactClearances += other.exactClearances;
            return *this;
        }
    };
}  // namespace ompl_mgs
