#pragma once
// The joint limits the time parameterisation uses for a planning group: velocities from the URDF (<limit
// velocity>), accelerations from the benchmark configuration (URDF has none), both scaled as configured.

#include <ompl/base/StateSpace.h>
#include <ompl_mgs/path/TimingSpec.h>
#include <ompl_mgs/path/TimeParameterization.h>
#include <ompl_mgs/robot/RobotModel.h>

#include <string>

namespace ompl_mgs
{
    /// Limits in the state space's copyToReals order (the group's variable order). A variable without a URDF
    /// velocity gets timing.defaultVelocity; one not named in timing.accelerationLimits gets
    /// timing.defaultAcceleration. A name in accelerationLimits that is no variable of the group throws
    /// InputError(configFile + ": time_parameterization.acceleration_limits.NAME", ...).
    JointLimits groupJointLimits(const RobotModel& robot, const PlanningGroup& group,
                                 const ompl::base::StateSpace& space, const TimingSpec& timing,
                                 const std::string& configFile);
}  // namespace ompl_mgs
