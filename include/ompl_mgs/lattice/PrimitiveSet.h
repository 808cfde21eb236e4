#pragma once
// A lattice's motion primitives in flat arrays, with their costs resolved, for the successor loop.

#include <ompl_mgs/lattice/EdgeCostKind.h>
#include <ompl_mgs/lattice/Lattice.h>
#include <ompl_mgs/lattice/MotionPrimitive.h>

#include <vector>

namespace ompl_mgs
{
    class PrimitiveSet
    {
      public:
        PrimitiveSet() = default;
        /// Validates every primitive against the lattice (dimension, non-zero, angular moves below half a
        /// turn) and throws InputError(where, ...) naming the offending primitive. Costs < 0 are derived from
        /// kind.
        PrimitiveSet(const Lattice& lattice, const std::vector<MotionPrimitive>& primitives,
                     EdgeCostKind kind, const std::string& where = "PrimitiveSet");

        std::size_t size() const { return costs_.size(); }
        const int* delta(std::size_t i) const { return deltas_.data() + i * dimension_; }
        double cost(std::size_t i) const { return costs_[i]; }
        double length(std::size_t i) const { return lengths_[i]; }
        bool isShort(std::size_t i) const { return isShort_[i] != 0; }
        bool hasShort() const { return hasShort_; }

        /// min over primitives of cost / length: a joint-space distance times this never overestimates the
        /// cost of moving that far (admissible scale), and prices a straight connecting edge in cost units.
        double costPerLength() const { return costPerLength_; }
        double longestLength() const { return longestLength_; }

      private:
        unsigned int dimension_ = 0;
        std::vector<int> deltas_;
        std::vector<double> costs_;
        std::vector<double> lengths_;
        std::vector<unsigned char> isShort_;
        bool hasShort_ = false;
        double costPerLength_ = 1.0;
        double longestLength_ = 0.0;
    };
}  // namespace ompl_mgs
