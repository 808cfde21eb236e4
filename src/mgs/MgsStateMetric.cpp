#include <ompl/base/StateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/mgs/detail/MgsStateMetric.h>

#include <cmath>
#include <string>

namespace ompl_mgs
{
    namespace
    {
        // The embedding is scaled down by this factor so that rounding can never make an embedded distance
        // exceed the true one (the exactness of the KD-tree search depends on that inequality).
        constexpr double EMBEDDING_SHRINK = 1.0 - 1e-9;

        void collectPeriods(const ompl::base::StateSpace& space, std::vector<double>& periods)
        {
            if (space.isCompound())
            {
                const auto* compound = space.as<ompl::base::CompoundStateSpace>();
                for (unsigned int i = 0; i < compound->getSubspaceCount(); ++i)
                    collectPeriods(*compound->getSubspace(i), periods);
                return;
            }
            const bool periodic = dynamic_cast<const ompl::base::SO2StateSpace*>(&space) != nullptr;
            const unsigned int count = space.getDimension();
            for (unsigned int i = 0; i < count; ++i)
                periods.push_back(periodic ? 2.0 * M_PI : 0.0);
        }
    }  // namespace

    MgsStateMetric::MgsStateMetric(std::vector<double> weights, std::vector<double> periods)
        : weights_(std::move(weights)), periods_(std::move(periods))
    {
        if (weights_.size() != periods_.size())
            throw InputError("MgsStateMetric", "weights (" + std::to_string(weights_.size()) +
                                                   ") and periods (" + std::to_string(periods_.size()) +
                                                   ") differ in size");
        radii_.assign(weights_.size(), 0.0);
        for (std::size_t i = 0; i < weights_.size(); ++i)
        {
            if (!(weights_[i] > 0.0) || !std::isfinite(weights_[i]))
                throw InputError("MgsStateMetric: weights[" + std::to_string(i) + "]",
                                 "must be finite and > 0");
            if (!(periods_[i] >= 0.0) || !std::isfinite(periods_[i]))
                throw InputError("MgsStateMetric: periods[" + std::to_string(i) + "]",
                                 "must be finite and >= 0");
            if (periods_[i] > 0.0)
            {
                radii_[i] = EMBEDDING_SHRINK * weights_[i] * periods_[i] / (2.0 * M_PI);
                embeddedDimension_ += 2;
            }
            else
                embeddedDimension_ += 1;
        }
    }

    MgsStateMetric MgsStateMetric::fromStateSpace(const ompl::base::StateSpace& space)
    {
        std::vector<double> periods;
        collectPeriods(space, periods);
        // copyToReals lays out one value per dimension for RealVector/SO2/SE2/SE3 and their compounds;
        // a space with another layout (SO3: 4 reals, 3 dimensions) is caught here.
        std::vector<double> probe;
        ompl::base::State* state = space.allocState();
        space.copyToReals(probe, state);
        space.freeState(state);
        if (probe.empty() && space.getDimension() > 0)
            throw InputError("MgsStateMetric: space '" + space.getName() + "'",
                             "not set up (copyToReals gives no values); call setup() first");
        if (probe.size() != periods.size())
            periods.assign(probe.size(), 0.0);
        std::vector<double> weights(periods.size(), 1.0);
        return MgsStateMetric(std::move(weights), std::move(periods));
    }

    double MgsStateMetric::squaredDistance(const double* a, const double* b) const
    {
        double sum = 0.0;
        for (std::size_t i = 0; i < weights_.size(); ++i)
        {
            double d = std::fabs(a[i] - b[i]);
            const double period = periods_[i];
            if (period > 0.0)
            {
                if (d >= period)
                    d = std::fmod(d, period);
                if (d > 0.5 * period)
                    d = period - d;
            }
            d *= weights_[i];
            sum += d * d;
        }
        return sum;
    }

    double MgsStateMetric::distance(const double* a, const double* b) const
    {
        return std::sqrt(squaredDistance(a, b));
    }

    void MgsStateMetric::embed(const double* values, double* out) const
    {
        std::size_t k = 0;
        for (std::size_t i = 0; i < weights_.size(); ++i)
        {
            if (periods_[i] > 0.0)
            {
                const double angle = 2.0 * M_PI * values[i] / periods_[i];
                out[k++] = radii_[i] * std::cos(angle);
                out[k++] = radii_[i] * std::sin(angle);
            }
            else
                out[k++] = EMBEDDING_SHRINK * weights_[i] * values[i];
        }
    }
}  // namespace ompl_mgs
