#pragma once
// The unit square with a disc obstacle of radius 0.2 at (0.5, 0.5), as an OMPL 2D real-vector space: the small
// world the root-selector and path-simplifier tests plan around.

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <memory>

namespace ompl_mgs
{
    namespace test
    {
        /// checkingResolution > 0 sets the state validity checking resolution (fraction of the space's extent).
        inline ompl::base::SpaceInformationPtr discWorld(double checkingResolution = 0.0)
        {
            auto space = std::make_shared<ompl::base::RealVectorStateSpace>(2);
            space->setBounds(0.0, 1.0);
            auto si = std::make_shared<ompl::base::SpaceInformation>(space);
            si->setStateValidityChecker(
                [](const ompl::base::State* s)
                {
                    const double* x = s->as<ompl::base::RealVectorStateSpace::StateType>()->values;
                    return (x[0] - 0.5) * (x[0] - 0.5) + (x[1] - 0.5) * (x[1] - 0.5) > 0.04;
                });
            if (checkingResolution > 0.0)
                si->setStateValidityCheckingResolution(checkingResolution);
            si->setup();
            return si;
        }
    }  // namespace test
}  // namespace ompl_mgs
