#include <ompl_mgs/path/Trajectory.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ompl_mgs
{
    namespace
    {
        double wrapAngle(double angle)
        {
            // Into [-pi, pi): the representation OMPL's SO(2) space uses.
            const double twoPi = 2.0 * M_PI;
            double wrapped = std::fmod(angle + M_PI, twoPi);
            if (wrapped < 0.0)
                wrapped += twoPi;
            return wrapped - M_PI;
        }
    }  // namespace

    Trajectory::Trajectory(unsigned int dimension, std::vector<bool> wraps)
        : dimension_(dimension), wraps_(std::move(wraps))
    {
        if (wraps_.size() != dimension_)
            throw std::invalid_argument("Trajectory: one wrap flag per joint expected");
    }

    void Trajectory::appendSegment(const Eigen::VectorXd& from, const Eigen::VectorXd& delta,
                                   const TrapezoidalProfile& profile)
    {
        if (from.size() != dimension_ || delta.size() != dimension_)
            throw std::invalid_argument("Trajectory: segment dimension differs from the trajectory's");
        const double end = profile.sample(profile.duration()).position;
        if (profile.duration() > 0.0 && std::abs(end - 1.0) > 1e-9)
            throw std::invalid_argument("Trajectory: a segment profile must run from 0 to 1");
        segments_.push_back(Segment{from, delta, duration_, profile});
        duration_ += profile.duration();
    }

    void Trajectory::sample(double t, Eigen::Ref<Eigen::VectorXd> position,
                            Eigen::Ref<Eigen::VectorXd> velocity,
                            Eigen::Ref<Eigen::VectorXd> acceleration) const
    {
        if (segments_.empty())
            throw std::logic_error("Trajectory: no segment to sample");
        t = std::clamp(t, 0.0, duration_);
        // The last segment starting at or before t (later segments win at shared boundaries).
        auto after = std::upper_bound(segments_.begin(), segments_.end(), t,
                                      [](double time, const Segment& s) { return time < s.startTime; });
        const Segment& segment = *(after == segments_.begin() ? after : after - 1);
        const TrapezoidalProfile::Sample s = segment.profile.sample(t - segment.startTime);
        position = segment.from + s.position * segment.delta;
        velocity = s.velocity * segment.delta;
        acceleration = s.acceleration * segment.delta;
        for (unsigned int j = 0; j < dimension_; ++j)
            if (wraps_[j])
                position[j] = wrapAngle(position[j]);
    }

    double Trajectory::peakJointVelocity(unsigned int joint) const
    {
        double peak = 0.0;
        for (const Segment& s : segments_)
            peak = std::max(peak, std::abs(s.delta[joint]) * s.profile.peakVelocity());
        return peak;
    }
}  // namespace ompl_mgs
