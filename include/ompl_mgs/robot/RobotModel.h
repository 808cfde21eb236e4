#pragma once
// A robot's kinematic tree, planning groups and collision geometry, read from URDF (+ SRDF).

#include <fcl/geometry/collision_geometry.h>
#include <ompl_mgs/robot/PackageResolver.h>
#include <ompl_mgs/robot/SphereCover.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace ompl_mgs
{
    enum class JointType
    {
        Revolute,
        Continuous,
        Prismatic,
        Fixed,
        Planar,
        Floating
    };

    /// One URDF joint. Joints are stored parents before children, so FK runs through them in order.
    struct Joint
    {
        std::string name;
        JointType type;
        int parentLink;
        int childLink;
        Eigen::Isometry3d origin;  ///< child frame in the parent frame at zero motion
        Eigen::Vector3d axis;      ///< unit axis (plane normal for planar joints)
        int firstVariable;         ///< -1 for fixed and mimic joints
        int variableCount;         ///< 0 for fixed and mimic joints
        int mimicJoint = -1;       ///< index of the joint this one mimics, -1 when none
        double mimicMultiplier = 1, mimicOffset = 0;
    };

    /// A named subset of joints from the SRDF.
    struct PlanningGroup
    {
        std::string name;
        std::vector<std::string> jointNames;  ///< every joint of the group (fixed and mimic ones included)
        std::vector<int> variables;           ///< robot variable indices, in group order
        std::string baseLink, tipLink;        ///< tip: chain tip, else last link of the group
    };

    /// One collision shape of a link, placed by origin in the link frame.
    struct LinkGeometry
    {
        std::shared_ptr<fcl::CollisionGeometryd> geometry;
        Eigen::Isometry3d origin;
        std::string description;  ///< e.g. "box 0.1x0.2x0.3", "mesh file.stl"
    };

    class RobotModel
    {
      public:
        /// Number of random configurations tried, without an SRDF, to find link pairs that never collide.
        static constexpr std::size_t SELF_COLLISION_SAMPLES = 2000;

        /// Reads a URDF and optionally an SRDF (srdfPath "" = none). Throws InputError naming the file (and
        /// element, joint or link) for every malformed input.
        static std::shared_ptr<const RobotModel> load(const std::string& urdfPath,
                                                      const std::string& srdfPath,
                                                      const PackageResolver& packages = PackageResolver());
        /// Same from XML text; srdfXml "" = none; relative mesh paths are taken relative to baseDir.
        static std::shared_ptr<const RobotModel> fromStrings(const std::string& urdfXml,
                                                             const std::string& srdfXml,
                                                             const PackageResolver& packages,
                                                             const std::string& baseDir);

        const std::string& name() const;

        /// Variables: one per revolute/continuous/prismatic joint, 3 (x, y, theta) per planar joint, 7
        /// (x y z qx qy qz qw) per floating joint; mimic joints have no variable of their own.
        std::size_t variableCount() const;
        const std::vector<std::string>& variableNames() const;
        int variableIndex(const std::string& name) const;  ///< -1 when unknown
        double variableLower(std::size_t i) const;
        double variableUpper(std::size_t i) const;
        /// false for continuous joints (and planar theta), and for variables without finite limits (planar
        /// x/y without <limit>, floating joints)
        bool variableBounded(std::size_t i) const;
        bool variableIsAngle(
            std::size_t i) const;                 ///< continuous joints and planar theta: wrap around at +-pi
        double maxVelocity(std::size_t i) const;  ///< from URDF <limit velocity>, 0 if absent
        std::vector<double> defaultPositions() const;  ///< 0 clamped into the limits (identity quaternions)

        std::size_t linkCount() const;
        const std::string& linkName(std::size_t i) const;
        int linkIndex(const std::string& name) const;   ///< -1 when unknown
        int parentJointOfLink(std::size_t link) const;  ///< -1 for the root link

        std::size_t jointCount() const;
        const Joint& joint(std::size_t i) const;
        int jointIndex(const std::string& name) const;  ///< -1 when unknown

        bool hasGroup(const std::string& name) const;
        const PlanningGroup& group(const std::string& name) const;  ///< throws InputError naming the group
        std::vector<std::string> groupNames() const;                ///< sorted by name

        /// World poses of all links (root link at identity), written into out[0..linkCount()); no allocation.
        void forwardKinematics(const double* positions, Eigen::Isometry3d* out) const;

        /// Geometric Jacobian (rows: linear xyz, then angular xyz; columns: all variables) of a point given
        /// in the link's frame, in world coordinates. J must be 6 x variableCount(); no allocation.
        void jacobian(const double* positions, std::size_t link, const Eigen::Vector3d& pointInLink,
                      Eigen::Ref<Eigen::Matrix<double, 6, Eigen::Dynamic>> J) const;

        const std::vector<LinkGeometry>& collisionGeometry(std::size_t link) const;

        /// Sphere cover of collisionGeometry(link)[shape] in the geometry's own frame (not moved by origin).
        /// Every cover of the robot is built on the first call (about 0.3 s for the meshed Panda), once per
        /// robot and thread-safe, so that loading a robot for FK, IK or plain FCL checks does not pay for it.
        const BodyCover& cover(std::size_t link, std::size_t shape) const;

        /// Self-collision pairs to check (a < b, sorted): all pairs of links with geometry except adjacent
        /// links (parent-child, also across fixed joints) and SRDF <disable_collisions>. Without an SRDF,
        /// pairs also disabled are those in collision at defaultPositions() and those never in collision over
        /// SELF_COLLISION_SAMPLES configurations drawn uniformly in the limits by a fixed-seed generator
        /// (MoveIt setup assistant's "default" and "never" rules).
        const std::vector<std::pair<int, int>>& selfCollisionPairs() const;
        bool selfCollisionEnabled(int linkA, int linkB) const;

        /// The reach bound used to size workspace grids: an upper bound on the distance from the root link of
        /// the origin of groupTipLink, of the links before it and of the links attached after it.
        double reachRadius(const std::string& groupTipLink) const;

        /// Robots are built by load() and fromStrings() only; public for std::make_shared.
        struct Data;
        explicit RobotModel(std::unique_ptr<Data> data);
        const Data& data() const;  ///< internal
        ~RobotModel();
        RobotModel(const RobotModel&) = delete;
        RobotModel& operator=(const RobotModel&) = delete;

      private:
        std::unique_ptr<Data> d_;
    };
}  // namespace ompl_mgs
