#include <fcl/geometry/collision_geometry.h>
#include <ompl_mgs/robot/PlanarBase.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ompl_mgs
{
    namespace
    {
        bool along(const Eigen::Vector3d& axis, int i)
        {
            return std::abs(std::abs(axis[i]) - 1.0) < 1e-9;
        }

        /// The joint owning a robot variable, -1 when none.
        int jointOfVariable(const RobotModel& robot, int variable)
        {
            for (std::size_t j = 0; j < robot.jointCount(); ++j)
            {
                const Joint& joint = robot.joint(j);
                if (joint.firstVariable >= 0 && variable >= joint.firstVariable &&
                    variable < joint.firstVariable + joint.variableCount)
                    return static_cast<int>(j);
            }
            return -1;
        }

        /// Whether every joint between the root and this link is fixed or in `allowed`.
        bool carriedOnly(const RobotModel& robot, std::size_t link, const std::vector<int>& allowed)
        {
            for (int j = robot.parentJointOfLink(link); j >= 0;
                 j = robot.parentJointOfLink(robot.joint(j).parentLink))
            {
                const Joint& joint = robot.joint(j);
                if (joint.type != JointType::Fixed &&
                    std::find(allowed.begin(), allowed.end(), j) == allowed.end())
                    return false;
            }
            return true;
        }
    }  // namespace

    std::optional<PlanarBase> findPlanarBase(const RobotModel& robot, const PlanningGroup& group)
    {
        const std::vector<double> zero = robot.defaultPositions();
        std::vector<Eigen::Isometry3d> poses(robot.linkCount());
        robot.forwardKinematics(zero.data(), poses.data());
        PlanarBase base;
        std::vector<int> baseJoints;
        for (std::size_t i = 0; i < group.variables.size(); ++i)
        {
            const int j = jointOfVariable(robot, group.variables[i]);
            if (j < 0 || !carriedOnly(robot, robot.joint(j).parentLink, baseJoints))
                continue;  // something that is not the base moves it
            const Joint& joint = robot.joint(j);
            const Eigen::Matrix3d frame = poses[joint.parentLink].linear() * joint.origin.linear();
            if (joint.type == JointType::Planar && group.variables[i] == joint.firstVariable &&
                i + 1 < group.variables.size() && along(frame * joint.axis, 2))
            {
                base.xVariable = static_cast<int>(i);
                base.yVariable = static_cast<int>(i + 1);
                baseJoints.push_back(j);
            }
            else if (joint.type == JointType::Prismatic)
            {
                const Eigen::Vector3d axis = frame * joint.axis;
                if (along(axis, 0) && base.xVariable < 0)
                    base.xVariable = static_cast<int>(i);
                else if (along(axis, 1) && base.yVariable < 0)
                    base.yVariable = static_cast<int>(i);
                else
                    continue;
                baseJoints.push_back(j);
            }
            else if ((joint.type == JointType::Revolute || joint.type == JointType::Continuous) &&
                     along(frame * joint.axis, 2) && !baseJoints.empty())
                baseJoints.push_back(j);  // the base's heading: it turns the footprint, not its position
        }
        if (base.xVariable < 0 || base.yVariable < 0)
            return std::nullopt;
        const auto limits = [&](int groupIndex, double& lower, double& upper)
        {
            const auto v = static_cast<std::size_t>(group.variables[static_cast<std::size_t>(groupIndex)]);
            const bool bounded = robot.variableBounded(v);
            lower = bounded ? robot.variableLower(v) : -std::numeric_limits<double>::infinity();
            upper = bounded ? robot.variableUpper(v) : std::numeric_limits<double>::infinity();
        };
        limits(base.xVariable, base.xLower, base.xUpper);
        limits(base.yVariable, base.yLower, base.yUpper);

        // The footprint: geometry of the links only base joints move, in the world at the zero position (the
        // base origin at the world origin).
        Eigen::AlignedBox3d box;
        for (std::size_t link = 0; link < robot.linkCount(); ++link)
        {
            if (robot.parentJointOfLink(link) < 0 || !carriedOnly(robot, link, baseJoints))
                continue;
            for (const LinkGeometry& g : robot.collisionGeometry(link))
            {
                g.geometry->computeLocalAABB();
                const fcl::AABBd& local = g.geometry->aabb_local;
                const Eigen::Isometry3d pose = poses[link] * g.origin;
                for (int corner = 0; corner < 8; ++corner)
                {
                    const Eigen::Vector3d p((corner & 1) ? local.max_[0] : local.min_[0],
                                            (corner & 2) ? local.max_[1] : local.min_[1],
                                            (corner & 4) ? local.max_[2] : local.min_[2]);
                    box.extend(pose * p);
                }
            }
        }
        if (!box.isEmpty())
        {
            base.inscribedRadius =
                std::max(0.0, std::min({-box.min().x(), box.max().x(), -box.min().y(), box.max().y()}));
            base.zMin = box.min().z();
            base.zMax = box.max().z();
        }
        return base;
    }
}  // namespace ompl_mgs
