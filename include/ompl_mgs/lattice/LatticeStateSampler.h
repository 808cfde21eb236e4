#pragma once
// An ompl::base::StateSampler that draws lattice points, so a lattice can serve sampling-based planners
// (e.g. PRM on the same discretisation). Random numbers come from the sampler's own ompl::RNG.

#include <ompl/base/StateSampler.h>
#include <ompl_mgs/lattice/Lattice.h>

#include <memory>
#include <vector>

namespace ompl_mgs
{
    class LatticeStateSampler : public ompl::base::StateSampler
    {
      public:
        /// lattice must have its origin set and be built over space.
        LatticeStateSampler(const ompl::base::StateSpace* space, std::shared_ptr<const Lattice> lattice);

        void sampleUniform(ompl::base::State* state) override;
        /// A lattice point with every value within distance (per axis) of near.
        void sampleUniformNear(ompl::base::State* state, const ompl::base::State* near,
                               double distance) override;
        /// A lattice point near a Gaussian sample (per-axis standard deviation stdDev) around mean.
        void sampleGaussian(ompl::base::State* state, const ompl::base::State* mean, double stdDev) override;

      private:
        void writeCoords(ompl::base::State* state);

        std::shared_ptr<const Lattice> lattice_;
        std::vector<LatticeCoord> coords_;
        std::vector<double> values_;
    };

    /// A StateSamplerAllocator for space->setStateSamplerAllocator(...), drawing points of lattice.
    ompl::base::StateSamplerAllocator latticeStateSamplerAllocator(std::shared_ptr<const Lattice> lattice);
}  // namespace ompl_mgs
