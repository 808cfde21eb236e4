#pragma once
// The node arena shared by all searches over one lattice: integer coordinates (packed, one row per node),
// the continuous values and the OMPL state, stored once per node. Lattice nodes are found by their
// coordinates through an open-addressing hash over the integers (never over rounded doubles).
// Off-lattice nodes (an exact goal, a connection point) are stored but not hashed.

#include <ompl/base/SpaceInformation.h>
#include <ompl_mgs/lattice/Lattice.h>
#include <ompl_mgs/search/NodeId.h>

#include <vector>

namespace ompl_mgs
{
    class NodeTable
    {
      public:
        NodeTable(ompl::base::SpaceInformationPtr si, unsigned int dimension);
        ~NodeTable();
        NodeTable(const NodeTable&) = delete;
        NodeTable& operator=(const NodeTable&) = delete;

        /// The lattice node with these coordinates, or INVALID_NODE.
        NodeId find(const LatticeCoord* coords) const;
        /// Adds a lattice node (its coordinates must not be present); copies state.
        NodeId addLatticeNode(const LatticeCoord* coords, const double* values,
                              const ompl::base::State* state);
        /// Adds a node that is not a lattice point (never returned by find); coords are its nearest point.
        NodeId addOffLatticeNode(const LatticeCoord* coords, const double* values,
                                 const ompl::base::State* state);

        std::size_t size() const { return states_.size(); }
        unsigned int dimension() const { return dimension_; }
        const LatticeCoord* coords(NodeId id) const { return coords_.data() + std::size_t(id) * dimension_; }
        const double* values(NodeId id) const { return values_.data() + std::size_t(id) * dimension_; }
        const ompl::base::State* state(NodeId id) const { return states_[id]; }
        bool onLattice(NodeId id) const { return onLattice_[id] != 0; }

        /// Frees every state; the table is empty and usable afterwards.
        void clear();
        /// Rough bytes held (for memory reports).
        std::size_t memoryBytes() const;

      private:
        NodeId add(const LatticeCoord* coords, const double* values, const ompl::base::State* state,
                   bool hashed);
        std::uint64_t hash(const LatticeCoord* coords) const;
        bool equal(NodeId id, const LatticeCoord* coords) const;
        void grow();

        ompl::base::SpaceInformationPtr si_;
        unsigned int dimension_;
        std::vector<LatticeCoord> coords_;
        std::vector<double> values_;
        std::vector<ompl::base::State*> states_;
        std::vector<unsigned char> onLattice_;
        // Open addressing with linear probing, size a power of two. A slot holds the node id (low 32 bits)
        // and the high 32 bits of its hash, so most mismatches are rejected without touching the coordinates.
        std::vector<std::uint64_t> slots_;
        std::size_t hashed_ = 0;
    };
}  // namespace ompl_mgs
