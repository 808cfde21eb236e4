#include <ompl_mgs/search/Heuristic.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ompl_mgs
{
    void JointDistanceHeuristic::addGoal(const double* values)
    {
        goals_.insert(goals_.end(), values, values + lattice_.dimension());
    }

    double JointDistanceHeuristic::estimate(const ompl::base::State*, const double* values) const
    {
        const unsigned int n = lattice_.dimension();
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t k = 0; k + n <= goals_.size(); k += n)
            best = std::min(best, lattice_.distance(values, goals_.data() + k));
        return goals_.empty() ? 0.0 : scale_ * best;
    }

    BaseAwareJointDistanceHeuristic::BaseAwareJointDistanceHeuristic(
        const Lattice& lattice, double scale, PlanarBaseDims dims,
        std::shared_ptr<const PlanarBaseDistance> base, const double* goal)
        : lattice_(lattice),
          scale_(scale),
          dims_(dims),
          base_(std::move(base)),
          goal_(goal, goal + lattice.dimension())
    {
    }

    double BaseAwareJointDistanceHeuristic::estimate(const ompl::base::State*, const double* values) const
    {
        // The squared joint distance less the base's straight x-y part, plus its floor distance squared.
        const double all = lattice_.distance(values, goal_.data());
        const double dx = values[dims_.x] - goal_[dims_.x];
        const double dy = values[dims_.y] - goal_[dims_.y];
        const double floor = base_->distance(values[dims_.x], values[dims_.y]);
        return scale_ * std::sqrt(std::max(0.0, all * all - dx * dx - dy * dy) + floor * floor);
    }

    void TaskSpaceHeuristic::addGoal(const ompl::base::State* goal)
    {
        std::array<double, 3> p{};
        provider_->endEffectorPosition(goal, p.data());
        goals_.push_back(p);
    }

    double TaskSpaceHeuristic::estimate(const ompl::base::State* state, const double*) const
    {
        if (goals_.empty())
            return 0.0;
        double p[3];
        provider_->endEffectorPosition(state, p);
        double best = std::numeric_limits<double>::infinity();
        for (const auto& g : goals_)
        {
            const double dx = p[0] - g[0], dy = p[1] - g[1], dz = p[2] - g[2];
            best = std::min(best, dx * dx + dy * dy + dz * dz);
        }
        return scale_ * std::sqrt(best);
    }

    double WorkspaceDistanceHeuristic::estimate(const ompl::base::State* state, const double*) const
    {
        double p[3];
        provider_->endEffectorPosition(state, p);
        return scale_ * distance_->distance(p) / distance_->cellSize();
    }

    double GoalDistanceHeuristic::estimate(const ompl::base::State* state, const double*) const
    {
        return scale_ * std::max(0.0, goal_->distanceGoal(state));
    }

    double FunctionHeuristic::estimate(const ompl::base::State* state, const double*) const
    {
        return fn_(state);
    }
}  // namespace ompl_mgs
