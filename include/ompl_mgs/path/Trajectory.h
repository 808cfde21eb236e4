#pragma once
// A time-parameterised joint-space path: straight segments between waypoints, each traversed rest to rest
// along a scalar trapezoidal profile, so every joint starts and stops with the others and the motion stays on
// the segment that the validity checker approved.

#include <ompl_mgs/path/TrapezoidalProfile.h>

#include <Eigen/Core>
#include <vector>

namespace ompl_mgs
{
    class Trajectory
    {
      public:
        /// One straight segment: q(t) = from + s(t - startTime) * delta with s the profile, s in [0, 1].
        struct Segment
        {
            Eigen::VectorXd from;
            Eigen::VectorXd delta;
            double startTime{0.0};
            TrapezoidalProfile profile;
        };

        /// @param dimension number of joints
        /// @param wraps     per joint, whether positions are angles to keep in [-pi, pi)
        Trajectory(unsigned int dimension, std::vector<bool> wraps);

        /// Appends a segment after the last one (its start time is set here). Throws std::invalid_argument on
        /// a dimension mismatch or a profile whose distance is not 1 (or 0 for a zero-length segment).
        void appendSegment(const Eigen::VectorXd& from, const Eigen::VectorXd& delta,
                           const TrapezoidalProfile& profile);

        unsigned int dimension() const { return dimension_; }
        double duration() const { return duration_; }
        const std::vector<Segment>& segments() const { return segments_; }

        /// Joint positions, velocities and accelerations at time t (clamped to [0, duration()]). The outputs
        /// must have dimension() entries; nothing is allocated. At a boundary between segments the later
        /// segment counts.
        void sample(double t, Eigen::Ref<Eigen::VectorXd> position, Eigen::Ref<Eigen::VectorXd> velocity,
                    Eigen::Ref<Eigen::VectorXd> acceleration) const;

        /// The largest |velocity| of joint j over the trajectory (exact, from the profiles' peaks).
        double peakJointVelocity(unsigned int joint) const;

      private:
        unsigned int dimension_;
        std::vector<bool> wraps_;
        std::vector<Segment> segments_;
        double duration_{0.0};
    };
}  // namespace ompl_mgs
