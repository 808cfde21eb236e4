#include <ompl_mgs/benchmark/SeededPathSimplifier.h>

namespace ompl_mgs
{
    SeededPathSimplifier::SeededPathSimplifier(const ompl::base::SpaceInformationPtr& si,
                                               const ompl::base::GoalPtr& goal, std::uint32_t seed)
        : ompl::geometric::PathSimplifier(si, goal)
    {
        reseed(seed);
    }

    void SeededPathSimplifier::reseed(std::uint32_t seed)
    {
        rng_.setLocalSeed(seed);
    }

    std::uint32_t simplifierSeed(const std::string& name)
    {
        std::uint32_t hash = 2166136261u;
        for (unsigned char c : name)
        {
            hash ^= c;
            hash *= 16777619u;
        }
        return hash;
    }
}  // namespace ompl_mgs
