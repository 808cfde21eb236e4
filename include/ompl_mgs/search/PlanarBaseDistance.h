#pragma once
// A distance for a mobile base's x-y position through free floor space (obstacles in the base's height band,
// grown by its footprint), seen by the search core as an interface; roots/FloorDistanceField implements it.
// Joint distance treats the base's x and y like any joint, straight through a table; with this distance in
// their place FOCAL knows the base must drive around it. Finite everywhere (searches stay complete).

namespace ompl_mgs
{
    class PlanarBaseDistance
    {
      public:
        virtual ~PlanarBaseDistance() = default;
        /// Computes the distance to the goal base position (once per query, inside solve()).
        virtual void prepare(double goalX, double goalY) = 0;
        /// Metres through free floor space from (x, y) to the goal position (after prepare()).
        virtual double distance(double x, double y) const = 0;
    };

    /// Where a planar base's x and y are among the lattice's values (copyToReals order).
    struct PlanarBaseDims
    {
        int x{-1};
        int y{-1};
        bool valid() const { return x >= 0 && y >= 0 && x != y; }
    };
}  // namespace ompl_mgs
