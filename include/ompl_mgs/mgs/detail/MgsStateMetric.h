#pragma once
// The distance MGS uses between continuous states of different sub-graphs (connect heuristic, nearest
// frontier state for TryToConnect, connect radius): a weighted Euclidean distance over the state's real
// values in which periodic values (SO2 angles, continuous joints) take the shorter way round.
//
// For the KD-tree every state is also embedded in a plain Euclidean space where the embedded distance
// never exceeds the true one: a plain value x maps to w*x, a periodic value of period P to the point of
// a circle of radius w*P/(2*pi). A chord is never longer than its arc, so a KD-tree search in the
// embedding that prunes with the true distance of the best candidate so far stays exact.

#include <cstddef>
#include <vector>

namespace ompl
{
    namespace base
    {
        class StateSpace;
    }
}  // namespace ompl

namespace ompl_mgs
{
    class MgsStateMetric
    {
      public:
        /// @param weights one weight per real value of a state (> 0)
        /// @param periods one period per real value: 0 for a plain value, else the period (2*pi for SO2)
        MgsStateMetric(std::vector<double> weights, std::vector<double> periods);

        /// The metric of an OMPL space: weight 1 per value; SO2 components (also inside compound spaces)
        /// are periodic. Other spaces count as plain real values (their copyToReals layout). The space
        /// must be set up (copyToReals needs it).
        static MgsStateMetric fromStateSpace(const ompl::base::StateSpace& space);

        std::size_t dimension() const { return weights_.size(); }
        std::size_t embeddedDimension() const { return embeddedDimension_; }
        bool isPeriodic(std::size_t i) const { return periods_[i] > 0.0; }

        /// True distance between two states given as real values (dimension() each).
        double distance(const double* a, const double* b) const;
        double squaredDistance(const double* a, const double* b) const;

        /// Writes the embedding of values (dimension()) into out (embeddedDimension()).
        void embed(const double* values, double* out) const;

      private:
        std::vector<double> weights_;
        std::vector<double> periods_;
        std::vector<double> radii_;  // circle radius of each periodic value, slightly shrunk (see embed)
        std::size_t embeddedDimension_{0};
    };
}  // namespace ompl_mgs
