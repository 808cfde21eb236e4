#pragma once
// A lattice over an OMPL state space: RealVector and SO2 subspaces, alone or in compound spaces.
// Each real value of a state (in copyToReals order) is one lattice axis with its own step. Coordinates are
// integers relative to an origin (the start state, so the start is exactly a lattice point); the continuous
// value of a coordinate is always computed from the integer, never accumulated, so a node has one state.
// SO2 axes wrap: their step is adjusted to divide a full turn and coordinates live in [0, period).

#include <ompl/base/SpaceInformation.h>
#include <ompl_mgs/lattice/MotionPrimitive.h>

#include <cstdint>
#include <string>
#include <vector>

namespace ompl_mgs
{
    using LatticeCoord = std::int32_t;

    struct LatticeAxis
    {
        bool angular = false;  ///< an SO2 value: wraps around, default step 1 degree
        double step = 0.0;
        double low = 0.0;  ///< bounds of the value (SO2: -pi, pi)
        double high = 0.0;
        int period = 0;             ///< steps per full turn (angular axes only)
        LatticeCoord minCoord = 0;  ///< coordinate range reachable inside the bounds (linear axes only)
        LatticeCoord maxCoord = 0;
        std::string subspace;  ///< name of the OMPL subspace the value belongs to, for messages
    };

    class Lattice
    {
      public:
        static constexpr double DEFAULT_ANGULAR_STEP = 3.14159265358979323846 / 180.0;  // 1 degree
        static constexpr double DEFAULT_LINEAR_STEP = 0.01;                             // 1 cm

        /// Analyses the space of si (which must be set up); throws InputError naming the subspace the lattice
        /// cannot represent (anything but RealVector, SO2 and compounds of them, or unbounded values).
        explicit Lattice(ompl::base::SpaceInformationPtr si);

        /// Overrides the steps: empty keeps the defaults, one value applies to every axis, otherwise one
        /// value per axis (values <= 0 keep that axis' default). Throws InputError(where, ...) on a wrong
        /// count.
        void setSteps(const std::vector<double>& steps, const std::string& where = "Lattice::setSteps");
        /// Puts the lattice origin at origin (coordinates 0). Must be called before the coordinate functions.
        void setOrigin(const ompl::base::State* origin);
        bool hasOrigin() const { return !origin_.empty(); }

        unsigned int dimension() const { return static_cast<unsigned int>(axes_.size()); }
        const LatticeAxis& axis(unsigned int i) const { return axes_[i]; }
        const std::vector<double>& origin() const { return origin_; }
        const ompl::base::SpaceInformationPtr& spaceInformation() const { return si_; }

        /// The real values of a state (copyToReals order) without allocating.
        void readValues(const ompl::base::State* state, double* values) const;
        void writeValues(const double* values, ompl::base::State* state) const;

        /// The nearest lattice point to values (linear axes clamped to the coordinate range).
        void nearestCoords(const double* values, LatticeCoord* coords) const;
        /// The continuous values of a lattice point.
        void coordsToValues(const LatticeCoord* coords, double* values) const;
        /// True when values is (within rounding) exactly the lattice point coords.
        bool isLatticePoint(const double* values, const LatticeCoord* coords) const;

        /// to = from + delta, wrapping angular axes; false when a linear axis leaves its range.
        bool applyDelta(const LatticeCoord* from, const int* delta, LatticeCoord* to) const
        {
            const unsigned int n = dimension();
            for (unsigned int i = 0; i < n; ++i)
            {
                const LatticeAxis& a = axes_[i];
                LatticeCoord c = from[i] + delta[i];
                if (a.angular)
                {
                    c %= a.period;
                    if (c < 0)
                        c += a.period;
                }
                else if (c < a.minCoord || c > a.maxCoord)
                    return false;
                to[i] = c;
            }
            return true;
        }

        /// Joint-space Euclidean distance (angular differences taken the short way round).
        double distance(const double* a, const double* b) const;
        /// Joint-space length of a primitive's move.
        double deltaLength(const int* delta) const;

        /// Single-joint primitives: +-longSteps on every axis, and +-shortSteps marked short (0 = none).
        std::vector<MotionPrimitive> singleJointPrimitives(int longSteps, int shortSteps) const;

      private:
        void collectAxes(const ompl::base::StateSpace& space, const std::string& path);
        void updateRanges();

        ompl::base::SpaceInformationPtr si_;
        std::vector<LatticeAxis> axes_;
        std::vector<ompl::base::StateSpace::ValueLocation> locations_;
        std::vector<double> origin_;
    };
}  // namespace ompl_mgs
