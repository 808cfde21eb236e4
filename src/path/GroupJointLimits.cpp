#include <ompl_mgs/InputError.h>
#include <ompl_mgs/path/GroupJointLimits.h>
#include <ompl_mgs/path/JointWaypoints.h>

#include <algorithm>

namespace ompl_mgs
{
    JointLimits groupJointLimits(const RobotModel& robot, const PlanningGroup& group,
                                 const ompl::base::StateSpace& space, const TimingSpec& timing,
                                 const std::string& configFile)
    {
        const std::size_t n = group.variables.size();
        if (space.getDimension() != n)
            throw InputError(configFile, "group '" + group.name + "' has " + std::to_string(n) +
                                             " variables but its state space " +
                                             std::to_string(space.getDimension()));
        JointLimits limits;
        limits.velocity.resize(static_cast<Eigen::Index>(n));
        limits.acceleration.resize(static_cast<Eigen::Index>(n));
        limits.wraps = wrappingDimensions(space);
        std::vector<std::string> names;
        for (std::size_t i = 0; i < n; ++i)
        {
            const auto variable = static_cast<std::size_t>(group.variables[i]);
            const std::string& name = robot.variableNames()[variable];
            names.push_back(name);
            const double urdfVelocity = robot.maxVelocity(variable);
            limits.velocity[static_cast<Eigen::Index>(i)] =
                (urdfVelocity > 0.0 ? urdfVelocity : timing.defaultVelocity) * timing.velocityScale;
            double acceleration = timing.defaultAcceleration;
            for (const auto& [joint, value] : timing.accelerationLimits)
                if (joint == name)
                    acceleration = value;
            limits.acceleration[static_cast<Eigen::Index>(i)] = acceleration * timing.accelerationScale;
        }
        for (const auto& entry : timing.accelerationLimits)
            if (std::find(names.begin(), names.end(), entry.first) == names.end())
                throw InputError(configFile + ": time_parameterization.acceleration_limits." + entry.first,
                                 "not a variable of group '" + group.name + "'");
        return limits;
    }
}  // namespace ompl_mgs
