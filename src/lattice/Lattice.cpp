#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/lattice/Lattice.h>

#include <cmath>
#include <limits>

namespace ob = ompl::base;

namespace ompl_mgs
{
    namespace
    {
        constexpr double TWO_PI = 2.0 * 3.14159265358979323846;

        // An angle difference taken the short way round, in [-pi, pi).
        double wrapDifference(double d)
        {
            d = std::fmod(d, TWO_PI);
            if (d >= 0.5 * TWO_PI)
                d -= TWO_PI;
            else if (d < -0.5 * TWO_PI)
                d += TWO_PI;
            return d;
        }
    }  // namespace

    Lattice::Lattice(ob::SpaceInformationPtr si) : si_(std::move(si))
    {
        if (!si_)
            throw InputError("Lattice", "no SpaceInformation");
        const ob::StateSpacePtr& space = si_->getStateSpace();
        collectAxes(*space, space->getName());
        locations_ = space->getValueLocations();
        if (locations_.size() != axes_.size())
            throw InputError("Lattice: " + space->getName(),
                             "the space exposes " + std::to_string(locations_.size()) +
                                 " real values but its subspaces describe " + std::to_string(axes_.size()) +
                                 " (call si->setup() before building the lattice)");
        if (axes_.empty())
            throw InputError("Lattice: " + space->getName(), "the space has no real values to discretise");
        setSteps({});
    }

    void Lattice::collectAxes(const ob::StateSpace& space, const std::string& path)
    {
        if (const auto* compound = dynamic_cast<const ob::CompoundStateSpace*>(&space))
        {
            for (unsigned int i = 0; i < compound->getSubspaceCount(); ++i)
            {
                const auto& sub = compound->getSubspace(i);
                collectAxes(*sub, path + "/" + sub->getName());
            }
            return;
        }
        if (const auto* so2 = dynamic_cast<const ob::SO2StateSpace*>(&space))
        {
            (void)so2;
            LatticeAxis a;
            a.angular = true;
            a.low = -0.5 * TWO_PI;
            a.high = 0.5 * TWO_PI;
            a.subspace = path;
            axes_.push_back(a);
            return;
        }
        if (const auto* rv = dynamic_cast<const ob::RealVectorStateSpace*>(&space))
        {
            const ob::RealVectorBounds& bounds = rv->getBounds();
            for (unsigned int i = 0; i < rv->getDimension(); ++i)
            {
                LatticeAxis a;
                a.low = bounds.low.at(i);
                a.high = bounds.high.at(i);
                a.subspace = path + "[" + std::to_string(i) + "]";
                if (!std::isfinite(a.low) || !std::isfinite(a.high) || !(a.high > a.low))
                    throw InputError("Lattice: " + a.subspace, "needs finite bounds with high > low");
                axes_.push_back(a);
            }
            return;
        }
        const std::size_t reals = space.getValueLocations().size();
        if (reals > 0 && reals == space.getDimension())
        {
            // Plain real values of a space we know nothing more about (e.g. MoveIt's joint-model space):
            // linear axes without known bounds; successors are checked with si->satisfiesBounds instead.
            for (std::size_t i = 0; i < reals; ++i)
            {
                LatticeAxis a;
                a.low = -std::numeric_limits<double>::infinity();
                a.high = std::numeric_limits<double>::infinity();
                a.subspace = path + "[" + std::to_string(i) + "]";
                axes_.push_back(a);
            }
            return;
        }
        throw InputError("Lattice: " + path,
                         "a lattice supports RealVector, SO2, compounds of them and spaces whose values are "
                         "plain reals (as many as dimensions); this subspace is of another type (type id " +
                             std::to_string(space.getType()) + ")");
    }

    void Lattice::setSteps(const std::vector<double>& steps, const std::string& where)
    {
        if (!steps.empty() && steps.size() != 1 && steps.size() != axes_.size())
            throw InputError(where, "expected 1 or " + std::to_string(axes_.size()) + " values, got " +
                                        std::to_string(steps.size()));
        for (std::size_t i = 0; i < axes_.size(); ++i)
        {
            LatticeAxis& a = axes_[i];
            double step = steps.empty() ? 0.0 : (steps.size() == 1 ? steps[0] : steps[i]);
            if (!std::isfinite(step))
                throw InputError(where, "value " + std::to_string(i + 1) + " is not finite");
            if (!(step > 0.0))
                step = a.angular ? DEFAULT_ANGULAR_STEP : DEFAULT_LINEAR_STEP;
            if (a.angular)
            {
                // The step must divide a full turn or wrapping would create a second, shifted lattice.
                a.period = std::max(2, static_cast<int>(std::lround(TWO_PI / step)));
                a.step = TWO_PI / a.period;
            }
            else
                a.step = std::min(step, a.high - a.low);
        }
        if (hasOrigin())
            updateRanges();
    }

    void Lattice::setOrigin(const ob::State* origin)
    {
        origin_.assign(axes_.size(), 0.0);
        readValues(origin, origin_.data());
        for (std::size_t i = 0; i < axes_.size(); ++i)
        {
            const LatticeAxis& a = axes_[i];
            if (!a.angular && (origin_[i] < a.low || origin_[i] > a.high))
            {
                origin_.clear();
                throw InputError("Lattice::setOrigin: " + a.subspace, "the origin lies outside the bounds");
            }
        }
        updateRanges();
    }

    void Lattice::updateRanges()
    {
        for (std::size_t i = 0; i < axes_.size(); ++i)
        {
            LatticeAxis& a = axes_[i];
            if (a.angular)
                continue;
            // Unbounded axes get a range well inside 32 bits so that applyDelta cannot overflow.
            constexpr double FAR = 1 << 29;
            const double spanLow = std::isfinite(a.low) ? (a.low - origin_[i]) / a.step : -FAR;
            const double spanHigh = std::isfinite(a.high) ? (a.high - origin_[i]) / a.step : FAR;
            if (spanHigh - spanLow > 2e9)
                throw InputError("Lattice: " + a.subspace, "too many lattice steps for 32-bit coordinates");
            a.minCoord = static_cast<LatticeCoord>(std::ceil(spanLow - 1e-9));
            a.maxCoord = static_cast<LatticeCoord>(std::floor(spanHigh + 1e-9));
        }
    }

    void Lattice::readValues(const ob::State* state, double* values) const
    {
        const ob::StateSpace& space = *si_->getStateSpace();
        for (std::size_t i = 0; i < locations_.size(); ++i)
            values[i] = *space.getValueAddressAtLocation(state, locations_[i]);
    }

    void Lattice::writeValues(const double* values, ob::State* state) const
    {
        const ob::StateSpace& space = *si_->getStateSpace();
        for (std::size_t i = 0; i < locations_.size(); ++i)
            *space.getValueAddressAtLocation(state, locations_[i]) = values[i];
    }

    void Lattice::nearestCoords(const double* values, LatticeCoord* coords) const
    {
        for (std::size_t i = 0; i < axes_.size(); ++i)
        {
            const LatticeAxis& a = axes_[i];
            if (a.angular)
            {
                long c = std::lround(wrapDifference(values[i] - origin_[i]) / a.step) % a.period;
                if (c < 0)
                    c += a.period;
                coords[i] = static_cast<LatticeCoord>(c);
            }
            else
            {
                double c = std::round((values[i] - origin_[i]) / a.step);
                c = std::min<double>(std::max<double>(c, a.minCoord), a.maxCoord);
                coords[i] = static_cast<LatticeCoord>(c);
            }
        }
    }

    void Lattice::coordsToValues(const LatticeCoord* coords, double* values) const
    {
        for (std::size_t i = 0; i < axes_.size(); ++i)
        {
            const LatticeAxis& a = axes_[i];
            double v = origin_[i] + coords[i] * a.step;
            if (a.angular)
            {
                if (v >= a.high)
                    v -= TWO_PI;
                if (v < a.low)
                    v += TWO_PI;
            }
            else
                v = std::min(std::max(v, a.low), a.high);  // rounding at the range ends
            values[i] = v;
        }
    }

    bool Lattice::isLatticePoint(const double* values, const LatticeCoord* coords) const
    {
        for (std::size_t i = 0; i < axes_.size(); ++i)
        {
            const LatticeAxis& a = axes_[i];
            double v = origin_[i] + coords[i] * a.step;
            double d = values[i] - v;
            if (a.angular)
                d = wrapDifference(d);
            if (std::fabs(d) > 1e-9 * a.step)
                return false;
        }
        return true;
    }

    double Lattice::distance(const double* a, const double* b) const
    {
        double sum = 0.0;
        for (std::size_t i = 0; i < axes_.size(); ++i)
        {
            const double d = axes_[i].angular ? wrapDifference(a[i] - b[i]) : a[i] - b[i];
            sum += d * d;
        }
        return std::sqrt(sum);
    }

    double Lattice::deltaLength(const int* delta) const
    {
        double sum = 0.0;
        for (std::size_t i = 0; i < axes_.size(); ++i)
        {
            const double d = delta[i] * axes_[i].step;
            sum += d * d;
        }
        return std::sqrt(sum);
    }

    std::vector<MotionPrimitive> Lattice::singleJointPrimitives(int longSteps, int shortSteps) const
    {
        if (longSteps < 1)
            throw InputError("Lattice::singleJointPrimitives", "long steps must be >= 1");
        std::vector<MotionPrimitive> result;
        const unsigned int n = dimension();
        for (unsigned int i = 0; i < n; ++i)
        {
            const int sets[2] = {longSteps, shortSteps};
            for (int s = 0; s < 2; ++s)
            {
                const int k = sets[s];
                if (k <= 0 || (s == 1 && k == longSteps))
                    continue;
                for (int sign : {1, -1})
                {
                    MotionPrimitive p;
                    p.delta.assign(n, 0);
                    p.delta[i] = sign * k;
                    p.isShort = s == 1;
                    result.push_back(std::move(p));
                }
            }
        }
        return result;
    }
}  // namespace ompl_mgs
