#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl_mgs/path/JointWaypoints.h>
#include <ompl_mgs/benchmark/QueryPerturbation.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace ob = ompl::base;

namespace ompl_mgs
{
    namespace
    {
        /// SplitMix64: a small, fully specified generator, so the noise is the same with any standard
        /// library.
        class SplitMix64
        {
          public:
            explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
            std::uint64_t next()
            {
                std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
                z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
                z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
                return z ^ (z >> 31);
            }
            /// Uniform in [-1, 1).
            double symmetric() { return static_cast<double>(next() >> 11) * 0x1.0p-52 - 1.0; }

          private:
            std::uint64_t state_;
        };

        /// Draws a valid perturbation of `state` into `out`; false after `attempts` invalid draws.
        bool perturbState(const ob::SpaceInformation& si, const ob::State* state,
                          const std::vector<bool>& wraps, double size, unsigned int attempts, SplitMix64& rng,
                          ob::State* out)
        {
            const ob::StateSpace& space = *si.getStateSpace();
            std::vector<double> original;
            space.copyToReals(original, state);
            std::vector<double> values(original.size());
            for (unsigned int attempt = 0; attempt < attempts; ++attempt)
            {
                for (std::size_t j = 0; j < values.size(); ++j)
                {
                    values[j] = original[j] + size * rng.symmetric();
                    if (wraps[j])
                        values[j] = std::remainder(values[j], 2.0 * M_PI);
                }
                space.copyFromReals(out, values);
                if (si.satisfiesBounds(out) && si.isValid(out))
                    return true;
            }
            return false;
        }
    }  // namespace

    std::uint64_t perturbationSeed(std::uint64_t seed, const std::string& queryName, unsigned int copy)
    {
        std::uint64_t h = 0xCBF29CE484222325ULL;  // FNV-1a over the name
        for (unsigned char c : queryName)
            h = (h ^ c) * 0x100000001B3ULL;
        SplitMix64 mix(seed ^ h ^ (static_cast<std::uint64_t>(copy) << 32));
        return mix.next();
    }

    ob::ProblemDefinitionPtr perturbedProblem(const ob::ProblemDefinitionPtr& base,
                                              const PerturbationSpec& spec, const std::string& queryName,
                                              unsigned int copy)
    {
        if (base->getStartStateCount() != 1)
            throw std::invalid_argument("perturbedProblem: the query must have exactly one start state");
        const ob::SpaceInformationPtr& si = base->getSpaceInformation();
        const std::vector<bool> wraps = wrappingDimensions(*si->getStateSpace());
        SplitMix64 rng(perturbationSeed(spec.seed, queryName, copy));

        auto pdef = std::make_shared<ob::ProblemDefinition>(si);
        if (base->hasOptimizationObjective())
            pdef->setOptimizationObjective(base->getOptimizationObjective());
        ob::ScopedState<> scratch(si);
        if (!perturbState(*si, base->getStartState(0), wraps, spec.size, spec.attempts, rng, scratch.get()))
            return nullptr;
        pdef->addStartState(scratch);

        const ob::GoalPtr& goal = base->getGoal();
        if (auto single = std::dynamic_pointer_cast<ob::GoalState>(goal))
        {
            auto moved = std::make_shared<ob::GoalState>(si);
            if (!perturbState(*si, single->getState(), wraps, spec.size, spec.attempts, rng, scratch.get()))
                return nullptr;
            moved->setState(scratch);
            moved->setThreshold(single->getThreshold());
            pdef->setGoal(moved);
        }
        else if (auto several = std::dynamic_pointer_cast<ob::GoalStates>(goal))
        {
            auto moved = std::make_shared<ob::GoalStates>(si);
            for (std::size_t i = 0; i < several->getStateCount(); ++i)
            {
                if (!perturbState(*si, several->getState(i), wraps, spec.size, spec.attempts, rng,
                                  scratch.get()))
                    return nullptr;
                moved->addState(scratch);
            }
            moved->setThreshold(several->getThreshold());
            pdef->setGoal(moved);
        }
        else
            pdef->setGoal(goal);  // pose goals: the region stays, only the start moves
        return pdef;
    }
}  // namespace ompl_mgs
