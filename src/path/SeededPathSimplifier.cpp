#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/config.h>
#include <ompl_mgs/path/SeededPathSimplifier.h>

namespace ompl_mgs
{
    namespace
    {
        /// simplifyMax repeats shortcutting while it helps: once, then up to five more times.
        constexpr unsigned int SHORTCUT_ROUNDS = 6;
        /// The same for vertex reduction within a round.
        constexpr unsigned int REDUCE_ROUNDS = 6;
        /// B-spline smoothing steps, and the minimum change as path length / divisor, as in simplifyMax.
        constexpr unsigned int SMOOTHING_STEPS = 3;
        constexpr double SMOOTHING_MIN_CHANGE_DIVISOR = 100.0;
        /// OMPL repeats rounds while vertex reduction keeps removing states, with no bound. Smoothing adds
        /// states back, so a bound keeps a pathological path from looping for ever; real paths stop in a few.
        constexpr unsigned int MAX_ROUNDS = 100;
    }  // namespace

    bool SeededPathSimplifier::shortcut(ompl::geometric::PathGeometric& path)
    {
        // OMPL 1.7 renamed shortcutPath to partialShortcutPath (ompl#1120, beside the new ropeShortcutPath);
        // its simplify() calls partialShortcutPath where 1.5's and 1.6's call shortcutPath: the same step.
#if OMPL_VERSION_VALUE >= 1007000
        return partialShortcutPath(path);
#else
        return shortcutPath(path);
#endif
    }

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

    template <typename Step>
    bool SeededPathSimplifier::keepIfValid(ompl::geometric::PathGeometric& path, const Step& step)
    {
        const ompl::geometric::PathGeometric before(path);
        step(path);
        if (path.check())
            return true;
        path = before;
        return false;
    }

    bool SeededPathSimplifier::simplifyDeterministically(ompl::geometric::PathGeometric& path)
    {
        if (path.getStateCount() < 3)
            return path.check();
        const ompl::base::PlannerTerminationCondition never = ompl::base::plannerNonTerminatingCondition();
        // Smoothing, shortcuts and better goals assume the triangle inequality (OMPL skips them otherwise).
        const bool metric = si_->getStateSpace()->isMetricSpace();
        bool reducing = true;
        for (unsigned int round = 0; reducing && round < MAX_ROUNDS; ++round)
        {
            if (metric)
            {
                keepIfValid(path,
                            [&](ompl::geometric::PathGeometric& p)
                            {
                                for (unsigned int i = 0; i < SHORTCUT_ROUNDS; ++i)
                                {
                                    const bool shortened = shortcut(p);
                                    const bool betterGoal = gsr_ ? findBetterGoal(p, never) : false;
                                    if (!shortened && !betterGoal)
                                        break;
                                }
                            });
                keepIfValid(
                    path, [&](ompl::geometric::PathGeometric& p)
                    { smoothBSpline(p, SMOOTHING_STEPS, p.length() / SMOOTHING_MIN_CHANGE_DIVISOR); });
            }
            const bool kept = keepIfValid(path,
                                          [&](ompl::geometric::PathGeometric& p)
                                          {
                                              reducing = reduceVertices(p);
                                              collapseCloseVertices(p);
                                              for (unsigned int i = 1; reducing && i < REDUCE_ROUNDS; ++i)
                                                  reducing = reduceVertices(p);
                                          });
            // An undone reduction would draw differently next round but could fail again: stop here.
            reducing = reducing && kept;
        }
        return path.check();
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
