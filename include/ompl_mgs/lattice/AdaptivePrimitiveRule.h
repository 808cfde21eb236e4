#pragma once
// The adaptive rule of the paper's appendix: short primitives are added to the long ones when a state is
// within a threshold of the start or of a goal, in joint space or (with a TaskSpaceProvider) in task space.

#include <ompl_mgs/lattice/Lattice.h>
#include <ompl_mgs/lattice/TaskSpaceProvider.h>

#include <array>
#include <memory>
#include <vector>

namespace ompl_mgs
{
    class AdaptivePrimitiveRule
    {
      public:
        AdaptivePrimitiveRule() = default;
        /// threshold in joint-space distance, or in metres when provider is given (task space).
        AdaptivePrimitiveRule(const Lattice* lattice, double threshold,
                              std::shared_ptr<const TaskSpaceProvider> provider = nullptr);

        /// Adds a state near which short primitives apply (the start, each goal).
        void addAnchor(const ompl::base::State* state, const double* values);
        void clearAnchors();

        bool useShort(const ompl::base::State* state, const double* values) const;
        bool inTaskSpace() const { return provider_ != nullptr; }

      private:
        const Lattice* lattice_ = nullptr;
        double threshold_ = 0.0;
        std::shared_ptr<const TaskSpaceProvider> provider_;
        std::vector<double> jointAnchors_;  // flat, dimension() per anchor
        std::vector<std::array<double, 3>> taskAnchors_;
    };
}  // namespace ompl_mgs
