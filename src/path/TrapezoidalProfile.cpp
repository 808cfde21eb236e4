#include <ompl_mgs/path/TrapezoidalProfile.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ompl_mgs
{
    TrapezoidalProfile::TrapezoidalProfile(double distance, double maxVelocity, double maxAcceleration)
        : distance_(distance), acceleration_(maxAcceleration)
    {
        if (!(distance >= 0.0) || !std::isfinite(distance))
            throw std::invalid_argument("TrapezoidalProfile: distance must be finite and non-negative");
        if (!(maxVelocity > 0.0) || !(maxAcceleration > 0.0) || !std::isfinite(maxVelocity) ||
            !std::isfinite(maxAcceleration))
            throw std::invalid_argument("TrapezoidalProfile: bounds must be finite and positive");
        if (distance == 0.0)
            return;
        // Distance covered while accelerating to maxVelocity and braking from it again.
        const double rampDistance = maxVelocity * maxVelocity / maxAcceleration;
        if (rampDistance >= distance)
        {
            // Triangular: the velocity bound is never reached.
            accelerationTime_ = std::sqrt(distance / maxAcceleration);
            peakVelocity_ = maxAcceleration * accelerationTime_;
            cruiseTime_ = 0.0;
        }
        else
        {
            accelerationTime_ = maxVelocity / maxAcceleration;
            peakVelocity_ = maxVelocity;
            cruiseTime_ = (distance - rampDistance) / maxVelocity;
        }
    }

    TrapezoidalProfile::Sample TrapezoidalProfile::sample(double t) const
    {
        Sample s;
        if (distance_ == 0.0)
            return s;
        const double total = duration();
        t = std::clamp(t, 0.0, total);
        const double cruiseBegin = accelerationTime_;
        const double cruiseEnd = accelerationTime_ + cruiseTime_;
        const double rampDistance = 0.5 * acceleration_ * accelerationTime_ * accelerationTime_;
        if (t < cruiseBegin)
        {
            s.position = 0.5 * acceleration_ * t * t;
            s.velocity = acceleration_ * t;
            s.acceleration = acceleration_;
        }
        else if (t < cruiseEnd)
        {
            s.position = rampDistance + peakVelocity_ * (t - cruiseBegin);
            s.velocity = peakVelocity_;
            s.acceleration = 0.0;
        }
        else
        {
            const double remaining = total - t;
            s.position = distance_ - 0.5 * acceleration_ * remaining * remaining;
            s.velocity = acceleration_ * remaining;
            s.acceleration = -acceleration_;
        }
        return s;
    }
}  // namespace ompl_mgs
