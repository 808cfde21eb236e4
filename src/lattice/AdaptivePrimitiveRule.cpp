#include <ompl_mgs/lattice/AdaptivePrimitiveRule.h>

#include <cmath>

namespace ompl_mgs
{
    AdaptivePrimitiveRule::AdaptivePrimitiveRule(const Lattice* lattice, double threshold,
                                                 std::shared_ptr<const TaskSpaceProvider> provider)
        : lattice_(lattice), threshold_(threshold), provider_(std::move(provider))
    {
    }

    void AdaptivePrimitiveRule::addAnchor(const ompl::base::State* state, const double* values)
    {
        if (provider_)
        {
            std::array<double, 3> p{};
            provider_->endEffectorPosition(state, p.data());
            taskAnchors_.push_back(p);
        }
        else
            jointAnchors_.insert(jointAnchors_.end(), values, values + lattice_->dimension());
    }

    void AdaptivePrimitiveRule::clearAnchors()
    {
        jointAnchors_.clear();
        taskAnchors_.clear();
    }

    bool AdaptivePrimitiveRule::useShort(const ompl::base::State* state, const double* values) const
    {
        if (!(threshold_ > 0.0))
            return false;
        if (provider_)
        {
            double p[3];
            provider_->endEffectorPosition(state, p);
            for (const auto& a : taskAnchors_)
            {
                const double dx = p[0] - a[0], dy = p[1] - a[1], dz = p[2] - a[2];
                if (dx * dx + dy * dy + dz * dz <= threshold_ * threshold_)
                    return true;
            }
            return false;
        }
        const unsigned int n = lattice_->dimension();
        for (std::size_t k = 0; k + n <= jointAnchors_.size(); k += n)
            if (lattice_->distance(values, jointAnchors_.data() + k) <= threshold_)
                return true;
        return false;
    }
}  // namespace ompl_mgs
