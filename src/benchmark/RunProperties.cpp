#include <ompl/util/String.h>
#include <ompl_mgs/path/JointWaypoints.h>
#include <ompl_mgs/path/PathCost.h>
#include <ompl_mgs/path/PathRecheck.h>
#include <ompl_mgs/benchmark/RunProperties.h>

namespace ompl_mgs
{
    void addPathProperties(const ompl::geometric::SimpleSetup& setup, const PathMeasurement& measurement,
                           ompl::tools::Benchmark::RunProperties& run)
    {
        if (!setup.haveExactSolutionPath())
            return;
        // SimpleSetup::getSolutionPath is not const in OMPL 1.5; the problem definition gives the same path.
        const auto path = std::dynamic_pointer_cast<ompl::geometric::PathGeometric>(
            setup.getProblemDefinition()->getSolutionPath());
        if (!path)
            return;
        const ompl::base::StateSpace& space = *setup.getStateSpace();
        const Trajectory trajectory =
            parameterizeTrapezoidal(jointWaypoints(space, *path), measurement.limits);
        const PathCost cost = computePathCost(trajectory, measurement.dt);
        run[runprop::PAPER_COST] = ompl::toString(cost.total);
        run[runprop::PATH_LENGTH] = ompl::toString(cost.length);
        run[runprop::VELOCITY_SUM] = ompl::toString(cost.velocity);
        run[runprop::ACCELERATION_SUM] = ompl::toString(cost.acceleration);
        run[runprop::DURATION] = ompl::toString(trajectory.duration());
        // With padding, the re-check runs against the real obstacles (an unpadded context of the query).
        const ompl::base::SpaceInformation& recheck =
            measurement.recheckSpace ? *measurement.recheckSpace : *setup.getSpaceInformation();
        run[runprop::VALID_FINE] = isPathValidFine(recheck, *path, measurement.recheckFactor) ? "1" : "0";
    }
}  // namespace ompl_mgs
