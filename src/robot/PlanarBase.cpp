#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/collision_geometry.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cone.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/robot/PlanarBase.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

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

        /// Grows box by the corners of the local bounding boxes of the link's collision shapes, placed at
        /// pose.
        void extendByGeometry(const RobotModel& robot, std::size_t link, const Eigen::Isometry3d& pose,
                              Eigen::AlignedBox3d& box)
        {
            for (const LinkGeometry& g : robot.collisionGeometry(link))
            {
                const fcl::AABBd& local = g.geometry->aabb_local;  // computed when the shape was read
                const Eigen::Isometry3d placed = pose * g.origin;
                for (int corner = 0; corner < 8; ++corner)
                {
                    const Eigen::Vector3d p((corner & 1) ? local.max_[0] : local.min_[0],
                                            (corner & 2) ? local.max_[1] : local.min_[1],
                                            (corner & 4) ? local.max_[2] : local.min_[2]);
                    box.extend(placed * p);
                }
            }
        }

        /// Highest point of a shape placed at pose: exact for primitives and meshes, so that a tilted link is
        /// not taken for taller than it is (its bounding box's corners would be).
        double shapeTop(const fcl::CollisionGeometryd& geometry, const Eigen::Isometry3d& pose)
        {
            const double z = pose.translation().z();
            const Eigen::Vector3d up = pose.linear().row(2).transpose();  // world z in the shape's frame
            const double axial = std::abs(up.z()), radial = std::sqrt(std::max(0.0, 1.0 - up.z() * up.z()));
            switch (geometry.getNodeType())
            {
                case fcl::GEOM_BOX:
                    return z +
                           0.5 *
                               static_cast<const fcl::Boxd&>(geometry).side.cwiseProduct(up.cwiseAbs()).sum();
                case fcl::GEOM_SPHERE:
                    return z + static_cast<const fcl::Sphered&>(geometry).radius;
                case fcl::GEOM_CYLINDER:
                {
                    const auto& c = static_cast<const fcl::Cylinderd&>(geometry);
                    return z + 0.5 * c.lz * axial + c.radius * radial;
                }
                case fcl::GEOM_CONE:  // base disc at -lz/2, apex at +lz/2: the higher of the two
                {
                    const auto& c = static_cast<const fcl::Coned&>(geometry);
                    return z + std::max(0.5 * c.lz * up.z(), -0.5 * c.lz * up.z() + c.radius * radial);
                }
                case fcl::GEOM_CAPSULE:
                {
                    const auto& c = static_cast<const fcl::Capsuled&>(geometry);
                    return z + 0.5 * c.lz * axial + c.radius;
                }
                default:
                    break;
            }
            if (const auto* mesh = dynamic_cast<const fcl::BVHModel<fcl::OBBRSSd>*>(&geometry);
                mesh != nullptr && mesh->num_vertices > 0)
            {
                double top = -std::numeric_limits<double>::infinity();
                for (int v = 0; v < mesh->num_vertices; ++v)
                    top = std::max(top, z + up.dot(mesh->vertices[v]));
                return top;
            }
            Eigen::AlignedBox3d box;  // anything else: its bounding box (computed when the shape was read)
            const fcl::AABBd& local = geometry.aabb_local;
            for (int corner = 0; corner < 8; ++corner)
                box.extend(pose * Eigen::Vector3d((corner & 1) ? local.max_[0] : local.min_[0],
                                                  (corner & 2) ? local.max_[1] : local.min_[1],
                                                  (corner & 4) ? local.max_[2] : local.min_[2]));
            return box.max().z();
        }
    }  // namespace

    double robotTop(const RobotModel& robot, const std::vector<double>& positions)
    {
        if (positions.size() != robot.variableCount())
            throw InputError("robotTop", "expected " + std::to_string(robot.variableCount()) +
                                             " positions, got " + std::to_string(positions.size()));
        std::vector<Eigen::Isometry3d> poses(robot.linkCount());
        robot.forwardKinematics(positions.data(), poses.data());
        double top = -std::numeric_limits<double>::infinity();
        for (std::size_t link = 0; link < robot.linkCount(); ++link)
            for (const LinkGeometry& g : robot.collisionGeometry(link))
                top = std::max(top, shapeTop(*g.geometry, poses[link] * g.origin));
        return top;
    }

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
            extendByGeometry(robot, link, poses[link], box);
        }
        if (!box.isEmpty())
        {
            base.inscribedRadius =
                std::max(0.0, std::min({-box.min().x(), box.max().x(), -box.min().y(), box.max().y()}));
            base.circumscribedRadius = Eigen::Vector2d(std::max(-box.min().x(), box.max().x()),
                                                       std::max(-box.min().y(), box.max().y()))
                                           .norm();
            base.zMin = box.min().z();
            base.zMax = box.max().z();
        }
        return base;
    }
}  // namespace ompl_mgs
