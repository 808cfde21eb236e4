#pragma once
// Forward kinematics for the cover checker's inner loop: the poses RobotModel::forwardKinematics gives, up to
// rounding (a few 1e-16 relative: a polynomial sine and cosine, and a flat joint list), about twice as
// fast. Sphere covers keep margins (10 micrometres) far above that difference; whatever FCL decides is
// decided on the model's own poses.

#include <ompl_mgs/robot/RobotModel.h>

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

namespace ompl_mgs
{
    /// sin(x) and cos(x) to about 1e-16 for |x| below about 1e5 (reduction by pi/2 in two parts, Taylor
    /// series on [-pi/4, pi/4]).
    inline void fastSinCos(double x, double& s, double& c)
    {
        // x = k pi/2 + r with |r| <= pi/4; pi/2 in two parts keeps r exact to about 1e-16 for moderate k.
        constexpr double twoOverPi = 0.63661977236758134308;
        constexpr double halfPiHigh = 1.5707963267341256e+00;
        constexpr double halfPiLow = 6.0771005065061922e-11;
        const double k = std::floor(x * twoOverPi + 0.5);
        const double r = (x - k * halfPiHigh) - k * halfPiLow;
        const double r2 = r * r;
        // Taylor series to r^15 and r^16: the next terms are below 5e-17 on [-pi/4, pi/4].
        const double sr =
            r +
            r * r2 *
                (-1.0 / 6 +
                 r2 * (1.0 / 120 + r2 * (-1.0 / 5040 +
                                         r2 * (1.0 / 362880 + r2 * (-1.0 / 39916800 +
                                                                    r2 * (1.0 / 6227020800 +
                                                                          r2 * (-1.0 / 1307674368000.0)))))));
        const double cr =
            1.0 +
            r2 * (-0.5 +
                  r2 * (1.0 / 24 +
                        r2 * (-1.0 / 720 +
                              r2 * (1.0 / 40320 +
                                    r2 * (-1.0 / 3628800 +
                                          r2 * (1.0 / 479001600 + r2 * (-1.0 / 87178291200.0 +
                                                                        r2 * (1.0 / 20922789888000.0))))))));
        switch (static_cast<long long>(k) & 3)
        {
            case 0:
                s = sr;
                c = cr;
                return;
            case 1:
                s = cr;
                c = -sr;
                return;
            case 2:
                s = -sr;
                c = -cr;
                return;
            default:
                s = -cr;
                c = sr;
                return;
        }
    }

    class FastKinematics
    {
      public:
        explicit FastKinematics(const RobotModel& model);

        /// World poses of all links into out[0 .. model.linkCount()); no allocation.
        void compute(const double* positions, Eigen::Isometry3d* out) const;

      private:
        struct Step
        {
            JointType type;
            int parent, child;
            Eigen::Matrix3d rotation;  ///< of the joint's origin
            Eigen::Vector3d translation;
            Eigen::Vector3d axis;
            bool axisZ;
            int variable;  ///< the variable it follows (mimic joints: their source), -1 for fixed joints
            double multiplier, offset;
        };
        std::vector<Step> steps_;
    };
}  // namespace ompl_mgs
