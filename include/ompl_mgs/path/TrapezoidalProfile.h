#pragma once
// A rest-to-rest trapezoidal velocity profile of a scalar from 0 to a given distance under velocity and
// acceleration bounds: accelerate at the bound, cruise at the velocity bound (if it is reached), decelerate.
// It is the minimum-time profile for these bounds, and the building block of TimeParameterization.

namespace ompl_mgs
{
    class TrapezoidalProfile
    {
      public:
        /// Position, velocity and acceleration of the profile at one instant.
        struct Sample
        {
            double position{0.0};
            double velocity{0.0};
            double acceleration{0.0};
        };

        TrapezoidalProfile() = default;

        /// @param distance     non-negative distance to travel
        /// @param maxVelocity  positive velocity bound
        /// @param maxAcceleration positive acceleration bound
        /// Throws std::invalid_argument on a negative distance or non-positive (or non-finite) bounds.
        TrapezoidalProfile(double distance, double maxVelocity, double maxAcceleration);

        double duration() const { return 2.0 * accelerationTime_ + cruiseTime_; }
        double accelerationTime() const { return accelerationTime_; }
        double cruiseTime() const { return cruiseTime_; }
        /// The highest velocity reached (the cruise velocity, or the apex of a triangular profile).
        double peakVelocity() const { return peakVelocity_; }

        /// The state at time t, clamped to [0, duration()]. Phases are half-open [begin, end): at a phase
        /// boundary the acceleration is that of the phase starting there; at t >= duration() it is the
        /// deceleration (a profile of zero distance has zero everywhere).
        Sample sample(double t) const;

      private:
        double distance_{0.0};
        double acceleration_{0.0};
        double accelerationTime_{0.0};
        double cruiseTime_{0.0};
        double peakVelocity_{0.0};
    };
}  // namespace ompl_mgs
