#pragma once
// One motion primitive of a lattice: a move by an integer number of lattice steps per dimension.
// Header-only on purpose: user code and test helpers build primitive sets without linking the lattice module.

#include <vector>

namespace ompl_mgs
{
    struct MotionPrimitive
    {
        /// Steps per lattice dimension (size = lattice dimension); at least one entry is non-zero.
        std::vector<int> delta;
        /// Edge cost of this move; a negative value means "derive it from the edge cost kind"
        /// (uniform: 1, length: the joint-space length of the move).
        double cost = -1.0;
        /// Short primitives are only applied near the start and the goal (the adaptive rule).
        bool isShort = false;
    };
}  // namespace ompl_mgs
