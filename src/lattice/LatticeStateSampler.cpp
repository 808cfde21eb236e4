#include <ompl_mgs/InputError.h>
#include <ompl_mgs/lattice/LatticeStateSampler.h>

#include <algorithm>
#include <cmath>

namespace ob = ompl::base;

namespace ompl_mgs
{
    LatticeStateSampler::LatticeStateSampler(const ob::StateSpace* space,
                                             std::shared_ptr<const Lattice> lattice)
        : ob::StateSampler(space), lattice_(std::move(lattice))
    {
        if (!lattice_ || !lattice_->hasOrigin())
            throw InputError("LatticeStateSampler", "needs a lattice with its origin set");
        if (lattice_->spaceInformation()->getStateSpace().get() != space)
            throw InputError("LatticeStateSampler", "the lattice was built over another state space");
        coords_.resize(lattice_->dimension());
        values_.resize(lattice_->dimension());
    }

    void LatticeStateSampler::writeCoords(ob::State* state)
    {
        lattice_->coordsToValues(coords_.data(), values_.data());
        lattice_->writeValues(values_.data(), state);
    }

    void LatticeStateSampler::sampleUniform(ob::State* state)
    {
        for (unsigned int i = 0; i < lattice_->dimension(); ++i)
        {
            const LatticeAxis& a = lattice_->axis(i);
            coords_[i] =
                a.angular ? rng_.uniformInt(0, a.period - 1) : rng_.uniformInt(a.minCoord, a.maxCoord);
        }
        writeCoords(state);
    }

    void LatticeStateSampler::sampleUniformNear(ob::State* state, const ob::State* near, double distance)
    {
        lattice_->readValues(near, values_.data());
        lattice_->nearestCoords(values_.data(), coords_.data());
        for (unsigned int i = 0; i < lattice_->dimension(); ++i)
        {
            const LatticeAxis& a = lattice_->axis(i);
            const int reach = static_cast<int>(std::floor(distance / a.step));
            int offset = rng_.uniformInt(-reach, reach);
            if (a.angular)
            {
                offset = std::max(-a.period / 2, std::min(offset, a.period / 2));
                coords_[i] = ((coords_[i] + offset) % a.period + a.period) % a.period;
            }
            else
                coords_[i] = std::max(a.minCoord, std::min(a.maxCoord, coords_[i] + offset));
        }
        writeCoords(state);
    }

    void LatticeStateSampler::sampleGaussian(ob::State* state, const ob::State* mean, double stdDev)
    {
        lattice_->readValues(mean, values_.data());
        for (unsigned int i = 0; i < lattice_->dimension(); ++i)
            values_[i] += rng_.gaussian(0.0, stdDev);
        lattice_->nearestCoords(values_.data(), coords_.data());
        writeCoords(state);
    }

    ob::StateSamplerAllocator latticeStateSamplerAllocator(std::shared_ptr<const Lattice> lattice)
    {
        return [lattice](const ob::StateSpace* space) -> ob::StateSamplerPtr
        {
            return std::make_shared<LatticeStateSampler>(space, lattice);
        };
    }
}  // namespace ompl_mgs
