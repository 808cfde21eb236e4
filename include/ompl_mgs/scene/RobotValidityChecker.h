#pragma once
// The FCL-backed OMPL validity checker of a planning group: joint limits, self-collision (the model's
// pairs, which honour the SRDF) and robot against world. Joints outside the group are held at fixed
// positions (the request's start state).
//
// Threads: isValid, clearance and explainInvalid are const and may be called from any number of threads at
// once (several planners, or OMPL's parallel tools). Each call borrows a scratch set (full position vector,
// link poses, the robot's FCL objects) from a small pool guarded by a mutex and returns it at the end, so a
// check allocates nothing once the pool holds one scratch set per concurrent thread. Robot geometry and the
// world are shared read-only. Counters are atomics.
//
// Padding (MoveIt's link padding): with padding p > 0 the links the group moves are checked against the world
// with grown copies of their shapes (box sides + p, sphere and capsule radius + p, cylinder radius + p and
// length + 2p), so a state is valid only when every moving link keeps about p from every obstacle. That
// covers the space a motion sweeps between two checked states. Links the group does not move (a base
// standing on its table) and self-collision keep the real shapes. p is fixed at construction.

#include <ompl/base/StateValidityChecker.h>
#include <ompl_mgs/robot/GroupStateSpace.h>
#include <ompl_mgs/robot/RobotModel.h>
#include <ompl_mgs/scene/CollisionWorld.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace ompl_mgs
{
    class RobotValidityChecker : public ompl::base::StateValidityChecker
    {
      public:
        /// si's state space must be makeGroupStateSpace(*model, group). fixedPositions: full robot positions
        /// (model->variableCount() values) giving the joints outside the group. padding: metres the moving
        /// links grow by against the world (0 = the real shapes).
        /// @throws InputError("padding", ...) when padding is negative or not finite, or when it is positive
        /// and a link the group moves has mesh collision geometry (only primitives can be grown exactly)
        RobotValidityChecker(const ompl::base::SpaceInformationPtr& si,
                             std::shared_ptr<const RobotModel> model, const PlanningGroup& group,
                             std::shared_ptr<const CollisionWorld> world, std::vector<double> fixedPositions,
                             double padding = 0.0);
        /// Same with a raw SpaceInformation (OMPL's own constructor style; si must outlive the checker).
        RobotValidityChecker(ompl::base::SpaceInformation* si, std::shared_ptr<const RobotModel> model,
                             const PlanningGroup& group, std::shared_ptr<const CollisionWorld> world,
                             std::vector<double> fixedPositions, double padding = 0.0);
        ~RobotValidityChecker() override;

        /// Joint limits, self-collision (real shapes), static links against the world (real shapes), moving
        /// links against the world (padded shapes).
        bool isValid(const ompl::base::State* state) const override;
        /// Smallest distance between the robot and the world (fcl::distance; self-distance is not included),
        /// measured with the shapes isValid uses: padded moving links, real static links. So with padding p a
        /// moving link at real distance d counts about d - p (less near box corners). Zero or negative in
        /// collision, +infinity for an empty world.
        double clearance(const ompl::base::State* state) const override;

        /// Why a state is invalid: "joint panda_joint4 out of limits", "panda_link5 <-> shelf_top" (robot
        /// link and world object; with padding also when the link only comes closer than the padding) or
        /// "panda_link3 <-> panda_link7" (self); nullopt when valid.
        /// Limits are reported first, then collisions of links the group cannot move (decided once, at
        /// construction), then self-collision, then the world, each in a fixed order.
        std::optional<std::string> explainInvalid(const ompl::base::State* state) const;

        /// The same three checks on full robot positions (model->variableCount() values).
        bool isValidFull(const double* positions) const;
        std::optional<std::string> explainInvalidFull(const double* positions) const;
        double clearanceFull(const double* positions) const;

        /// Number of isValid calls (all threads) and how many of them were invalid.
        std::uint64_t checkCount() const { return checks_.load(std::memory_order_relaxed); }
        std::uint64_t invalidCount() const { return invalid_.load(std::memory_order_relaxed); }
        void resetCounters();

        const GroupStateMapping& mapping() const { return mapping_; }
        const RobotModel& model() const { return *model_; }
        const CollisionWorld& world() const { return *world_; }
        const PlanningGroup& group() const { return group_; }
        /// Metres the moving links grow by against the world.
        double padding() const { return padding_; }

      private:
        struct Scratch;
        /// What made a state invalid: the kind and the bodies or joint involved.
        struct Finding
        {
            enum class Kind
            {
                None,
                JointLimit,
                SelfCollision,
                WorldCollision
            } kind{Kind::None};
            int first{-1};   ///< variable index (limits) or robot body index
            int second{-1};  ///< robot body index (self) or world body index
        };
        /// One collision shape of a robot link.
        struct RobotBody
        {
            int link;
            int geometry;
        };

        void initialise(std::vector<double> fixedPositions);
        /// Grown copies of the moving links' shapes (paddedGeometry_), when padding_ > 0.
        void makePaddedGeometry();
        std::unique_ptr<Scratch> acquire() const;
        void release(std::unique_ptr<Scratch> scratch) const;
        /// Runs the checks on scratch.positions and stops at the first finding.
        Finding evaluate(Scratch& scratch) const;
        /// The first colliding pair among pairs, else the first of worldBodies touching the world
        /// (robot placed already).
        Finding findCollision(Scratch& scratch, const std::vector<std::pair<int, int>>& pairs,
                              const std::vector<int>& worldBodies) const;
        /// Whether a group variable moves link (through its chain of parent joints, mimic joints included).
        bool linkMovesWithGroup(int link) const;
        /// Places the robot's FCL objects at the link poses of scratch.positions.
        void placeRobot(Scratch& scratch) const;
        /// Smallest robot-world distance at scratch.positions.
        double worldDistance(Scratch& scratch) const;
        std::string describe(const Finding& finding) const;

        std::shared_ptr<const RobotModel> model_;
        PlanningGroup group_;
        std::shared_ptr<const CollisionWorld> world_;
        GroupStateMapping mapping_;

        std::vector<int> boundedGroupVariables_;      ///< group variables with limits
        std::vector<RobotBody> robotBodies_;          ///< every shape of every link, link order
        std::vector<std::pair<int, int>> selfPairs_;  ///< pairs from model.selfCollisionPairs(), one moving
        std::vector<int> movingBodies_;               ///< bodies a group variable moves
        std::vector<int> staticBodies_;               ///< bodies that keep their pose (joints held fixed)
        double padding_{0.0};
        /// Per robot body: the grown shape used against the world, null = the real shape (static bodies, or
        /// no padding).
        std::vector<std::shared_ptr<fcl::CollisionGeometryd>> paddedGeometry_;
        Finding staticFinding_;  ///< collision among static bodies, decided at construction

        mutable std::mutex poolMutex_;
        mutable std::vector<std::unique_ptr<Scratch>> pool_;
        mutable std::atomic<std::uint64_t> checks_{0};
        mutable std::atomic<std::uint64_t> invalid_{0};
    };
}  // namespace ompl_mgs
