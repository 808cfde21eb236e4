#pragma once
// How a path is timed for the metrics: the sampling step and the joint limits' sources and scales
// (benchmark configuration field time_parameterization; mgs_plan uses the defaults).

#include <string>
#include <utility>
#include <vector>

namespace ompl_mgs
{
    struct TimingSpec
    {
        double dt{0.1};                   ///< sampling step of V and A (s)
        double velocityScale{1.0};        ///< applied to the URDF velocity limits
        double accelerationScale{1.0};    ///< applied to the acceleration limits
        double defaultVelocity{1.0};      ///< where the URDF gives no velocity limit
        double defaultAcceleration{5.0};  ///< for joints not in accelerationLimits
        std::vector<std::pair<std::string, double>> accelerationLimits;  ///< joint/variable name -> limit
    };
}  // namespace ompl_mgs
