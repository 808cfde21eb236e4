#pragma once
// A hand-made three-link arm for scene tests, with answers that can be worked out on paper.
//
// base_link: box 0.2 x 0.2 x 0.1 centred at the origin (z in [-0.05, 0.05]).
// joint1, joint2, joint3: revolute about z, limits +-2.9 rad (joint1 +-3.1), at heights z = 0.11:
//   link1: box 0.5 x 0.1 x 0.1 from its joint along +x (centre 0.25, 0, 0 in the link frame)
//   link2: the same, joint2 at x = 0.5 in link1
//   link3: box 0.4 x 0.1 x 0.1 (centre 0.2, 0, 0), joint3 at x = 0.5 in link2
// At zero the arm lies along +x: link3's far face is the plane x = 1.4, y in [-0.05, 0.05],
// z in [0.06, 0.16]. With joint2 = joint3 = 2.8 link3 folds back across link1 (a self-collision).
// Groups: "arm" (all three joints), "elbow" (joint2 and joint3 only).
// Also the requests and problem contexts the scene tests build on it.

#include <ompl_mgs/robot/PackageResolver.h>
#include <ompl_mgs/robot/RobotModel.h>
#include <ompl_mgs/scene/ProblemContext.h>

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

namespace ompl_mgs_test
{
    inline std::string tinyArmUrdf()
    {
        return R"(<?xml version="1.0"?>
<robot name="tiny_arm">
  <link name="base_link">
    <collision><geometry><box size="0.2 0.2 0.1"/></geometry></collision>
  </link>
  <link name="link1">
    <collision><origin xyz="0.25 0 0"/><geometry><box size="0.5 0.1 0.1"/></geometry></collision>
  </link>
  <link name="link2">
    <collision><origin xyz="0.25 0 0"/><geometry><box size="0.5 0.1 0.1"/></geometry></collision>
  </link>
  <link name="link3">
    <collision><origin xyz="0.2 0 0"/><geometry><box size="0.4 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="base_link"/><child link="link1"/><origin xyz="0 0 0.11"/><axis xyz="0 0 1"/>
    <limit lower="-3.1" upper="3.1" effort="1" velocity="1"/>
  </joint>
  <joint name="joint2" type="revolute">
    <parent link="link1"/><child link="link2"/><origin xyz="0.5 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="1" velocity="1"/>
  </joint>
  <joint name="joint3" type="revolute">
    <parent link="link2"/><child link="link3"/><origin xyz="0.5 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="1" velocity="1"/>
  </joint>
</robot>
)";
    }

    /// extraSrdf is inserted into the SRDF (e.g. a disable_collisions element).
    inline std::string tinyArmSrdf(const std::string& extraSrdf = "")
    {
        return R"(<?xml version="1.0"?>
<robot name="tiny_arm">
  <group name="arm"><chain base_link="base_link" tip_link="link3"/></group>
  <group name="elbow"><joint name="joint2"/><joint name="joint3"/></group>
)" + extraSrdf +
               R"(
</robot>
)";
    }

    inline std::shared_ptr<const ompl_mgs::RobotModel> tinyArm(const std::string& extraSrdf = "")
    {
        return ompl_mgs::RobotModel::fromStrings(tinyArmUrdf(), tinyArmSrdf(extraSrdf),
                                                 ompl_mgs::PackageResolver(), ".");
    }

    /// A request for group (a group of the tiny arm) starting at the full positions start (joint1..3).
    inline ompl_mgs::MotionPlanRequest armRequest(const std::string& group, std::vector<double> start)
    {
        ompl_mgs::MotionPlanRequest request;
        request.groupName = group;
        request.startState.names = {"joint1", "joint2", "joint3"};
        request.startState.positions = std::move(start);
        return request;
    }

    /// The problem context of request on the tiny arm (with extraSrdf) in scene, moving links padded (metres).
    inline std::shared_ptr<ompl_mgs::ProblemContext> tinyArmContext(
        const ompl_mgs::PlanningScene& scene, const ompl_mgs::MotionPlanRequest& request,
        double padding = 0.0, const std::string& extraSrdf = "")
    {
        return ompl_mgs::ProblemContext::build(tinyArm(extraSrdf), scene, "scene.yaml", request,
                                               "request.yaml", "", ompl_mgs::PackageResolver(),
                                               ompl_mgs::ProblemFiles().motionResolution, padding);
    }

    /// The pose of link3's far face centre, with link3's orientation, at full positions q.
    inline Eigen::Isometry3d link3Tip(const ompl_mgs::RobotModel& robot, const std::vector<double>& q)
    {
        std::vector<Eigen::Isometry3d> poses(robot.linkCount());
        robot.forwardKinematics(q.data(), poses.data());
        return poses[static_cast<std::size_t>(robot.linkIndex("link3"))] *
               Eigen::Translation3d(0.4, 0.0, 0.0);
    }
}  // namespace ompl_mgs_test
