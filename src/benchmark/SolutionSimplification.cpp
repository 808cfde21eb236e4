#include <ompl/util/String.h>
#include <ompl/util/Time.h>
#include <ompl_mgs/benchmark/SolutionSimplification.h>

namespace ompl_mgs
{
    namespace
    {
        /// OMPL's strict check: the same path at four times as many motion checks per segment.
        constexpr unsigned int STRICT_SEGMENT_FACTOR = 4;
    }  // namespace

    void simplifySolutionOfRun(ompl::geometric::SimpleSetup& setup, SeededPathSimplifier& simplifier,
                               ompl::tools::Benchmark::RunProperties& run)
    {
        if (!setup.haveSolutionPath())
            return;
        const auto path = std::dynamic_pointer_cast<ompl::geometric::PathGeometric>(
            setup.getProblemDefinition()->getSolutionPath());
        if (!path)
            return;
        const ompl::time::point started = ompl::time::now();
        const bool valid = simplifier.simplifyDeterministically(*path);
        run["simplification time REAL"] = ompl::toString(ompl::time::seconds(ompl::time::now() - started));
        run["simplified solution length REAL"] = ompl::toString(path->length());
        run["simplified solution smoothness REAL"] = ompl::toString(path->smoothness());
        run["simplified solution clearance REAL"] = ompl::toString(path->clearance());
        run["simplified solution segments INTEGER"] = std::to_string(path->getStateCount() - 1);
        run["simplified correct solution BOOLEAN"] = std::to_string(valid);
        ompl::base::StateSpace& space = *setup.getStateSpace();
        const unsigned int factor = space.getValidSegmentCountFactor();
        space.setValidSegmentCountFactor(factor * STRICT_SEGMENT_FACTOR);
        run["simplified correct solution strict BOOLEAN"] = std::to_string(path->check());
        space.setValidSegmentCountFactor(factor);
    }
}  // namespace ompl_mgs
