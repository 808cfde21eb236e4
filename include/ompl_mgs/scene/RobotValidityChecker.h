#pragma once
// The OMPL validity checker of a planning group: joint limits, self-collision (the model's pairs, which
// honour the SRDF) and robot against world. Joints outside the group are held at fixed positions (the
// request's start state).
//
// Two ways to decide a state, with the same answers (StateCheck, docs/scene.md):
// - Covers (default): each body's sphere cover (computed when the robot was loaded) against a distance grid
//   of the world (made here, once), and against the other bodies' covers. A pair whose covers keep apart is
//   free; a pair where an inner ball reaches deep into the other body is in contact; FCL's narrow phase
//   decides only the pairs in between. The verdict is FCL's verdict on the same geometry.
// - Fcl: FCL's broadphase and narrow phase for everything (the reference).
//
// Threads: isValid, clearance and explainInvalid are const and may be called from any number of threads at
// once (several planners, or OMPL's parallel tools). Each call borrows a scratch set (full position vector,
// link poses, the robot's FCL objects, the cover checker's working memory, counters) from a small pool
// guarded by a mutex and returns it at the end, so a check allocates nothing once the pool holds one scratch
// set per concurrent thread. Robot geometry and the world are shared read-only.
//
// Padding (MoveIt's link padding): with padding p > 0 the links the group moves are checked against the world
// as grown shapes: primitives grow exactly (box sides + 2p, sphere and capsule radius + p, cylinder radius +
// p and length + 2p), meshes are checked as their cover's fine spheres grown by p (the spheres hold every
// triangle, so the grown spheres hold every point within p of the mesh). Links the group does not move (a
// base standing on its table) and self-collision keep the real shapes. p is fixed at construction.

#include <ompl/base/StateValidityChecker.h>
#include <ompl_mgs/robot/GroupStateSpace.h>
#include <ompl_mgs/robot/RobotModel.h>
#include <ompl_mgs/scene/CheckerCounters.h>
#include <ompl_mgs/scene/CollisionWorld.h>
#include <ompl_mgs/scene/ValidityOptions.h>

#include <atomic>
#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace ompl_mgs
{
    class CoverChecker;
    class FastKinematics;
    struct AxisShape;
    struct BoxShape;

    class RobotValidityChecker : public ompl::base::StateValidityChecker
    {
      public:
        /// si's state space must be makeGroupStateSpace(*model, group). fixedPositions: full robot positions
        /// (model->variableCount() values) giving the joints outside the group. padding: metres the moving
        /// links grow by against the world (0 = the real shapes). check: how states are decided.
        /// @throws InputError("padding", ...) when padding is negative or not finite
        RobotValidityChecker(const ompl::base::SpaceInformationPtr& si,
                             std::shared_ptr<const RobotModel> model, const PlanningGroup& group,
                             std::shared_ptr<const CollisionWorld> world, std::vector<double> fixedPositions,
                             double padding = 0.0, StateCheck check = StateCheck::Covers);
        /// Same with a raw SpaceInformation (OMPL's own constructor style; si must outlive the checker).
        RobotValidityChecker(ompl::base::SpaceInformation* si, std::shared_ptr<const RobotModel> model,
                             const PlanningGroup& group, std::shared_ptr<const CollisionWorld> world,
                             std::vector<double> fixedPositions, double padding = 0.0,
                             StateCheck check = StateCheck::Covers);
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
        /// "panda_link3 <-> panda_link7" (self); nullopt when valid. Always found by FCL (so the text is the
        /// same in both modes). Limits are reported first, then collisions of links the group cannot move
        /// (decided once, at construction), then self-collision, then the world, each in a fixed order.
        std::optional<std::string> explainInvalid(const ompl::base::State* state) const;

        /// The same three checks on full robot positions (model->variableCount() values).
        bool isValidFull(const double* positions) const;
        std::optional<std::string> explainInvalidFull(const double* positions) const;
        double clearanceFull(const double* positions) const;

        /// Number of state checks (isValid, isValidFull, all threads) and how many of them were invalid.
        std::uint64_t checkCount() const { return counters().states; }
        std::uint64_t invalidCount() const { return counters().invalidStates; }
        /// Every counter: how many checks each level decided, and the motion validator's counts. Exact
        /// when no check runs at the same time.
        CheckerCounters counters() const;
        /// Zeroes every counter (call it while no check runs).
        void resetCounters();

        const GroupStateMapping& mapping() const { return mapping_; }
        const RobotModel& model() const { return *model_; }
        const CollisionWorld& world() const { return *world_; }
        const PlanningGroup& group() const { return group_; }
        /// Metres the moving links grow by against the world.
        double padding() const { return padding_; }
        StateCheck stateCheck() const { return check_; }

      private:
        friend class RobotMotionValidator;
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
        /// What a robot body is checked as against the world: its own shape, or (with padding) a grown
        /// primitive or one of the spheres of a padded mesh, at offset in the link's frame.
        struct WorldPart
        {
            std::shared_ptr<fcl::CollisionGeometryd> geometry;  ///< null: the body's own shape
            Eigen::Isometry3d offset{Eigen::Isometry3d::Identity()};
        };

        void initialise(std::vector<double> fixedPositions);
        /// The world parts of every body (worldParts_, partBegin_).
        void makeWorldParts();
        std::unique_ptr<Scratch> acquire() const;
        void release(std::unique_ptr<Scratch> scratch) const;
        /// Runs the checks on scratch.positions and stops at the first finding: the cover checker and FCL
        /// for what it leaves open (Covers), or FCL alone.
        Finding evaluate(Scratch& scratch) const;
        Finding evaluateFcl(Scratch& scratch) const;
        Finding evaluateCovers(Scratch& scratch) const;
        /// Joint limits of the group's bounded variables.
        Finding checkLimits(const double* positions) const;
        /// FCL on the pairs the cover checker left open (scratch's work lists).
        Finding undecidedPairs(Scratch& scratch) const;
        /// The first colliding pair among pairs, else the first of worldBodies touching the world
        /// (robot placed already).
        Finding findCollision(Scratch& scratch, const std::vector<std::pair<int, int>>& pairs,
                              const std::vector<int>& worldBodies) const;
        /// FCL on self pair (a, b) placed already: bounding boxes, then the narrow phase.
        bool selfPairCollides(Scratch& scratch, int a, int b) const;
        /// Whether a group variable moves link (through its chain of parent joints, mimic joints included).
        bool linkMovesWithGroup(int link) const;
        /// Places the robot's FCL objects at the link poses of scratch.positions.
        void placeRobot(Scratch& scratch) const;
        /// Places one body's FCL objects (its own and its world parts) at scratch.linkPoses, once per check.
        void placeBody(Scratch& scratch, int body) const;
        /// FCL's distance from moving body's world parts (padded) to the world, and between the bodies of
        /// self pair (a, b), at scratch.positions (placed here with the model's kinematics). The motion
        /// validator's last resort where a cover's clearance bound falls short of what a segment needs:
        /// near contact the covers' volume excess leaves them at or below zero while the body keeps clear.
        /// Spheres and capsules are measured in closed form at scratch.linkPoses (AxisDistance.h: a lower
        /// bound within 1e-9 m of FCL's distance, without GJK), boxes against boxes and spheres too
        /// (BoxDistance.h), capsules and spheres against a box (self pairs), other shapes and capsules
        /// against meshes with FCL; a cylinder's capsule is tried before FCL (a lower bound). Exact only
        /// below `below`: at or above it the result is some lower bound of at least `below` (a certificate
        /// asking for that much needs no more).
        double exactWorldClearance(Scratch& scratch, int body,
                                   double below = std::numeric_limits<double>::infinity()) const;
        double exactSelfDistance(Scratch& scratch, int a, int b,
                                 double below = std::numeric_limits<double>::infinity()) const;
        /// Self pair (a, b) from their spheres, capsules (a cylinder's: the capsule around it) and boxes at
        /// scratch.linkPoses: exact (within 1e-9 m below `below`) when closedFormSelfDistance(a, b), else a
        /// lower bound; none when the shapes are not such a pair.
        std::optional<double> roundSelfDistance(const Scratch& scratch, int a, int b, double below) const;
        /// Whether exactSelfDistance(a, b) is closed form (spheres and capsules against each other or a box):
        /// then it costs less than refining the covers' bound.
        bool closedFormSelfDistance(int a, int b) const;
        /// Whether exactWorldClearance(body) needs no FCL (its parts are spheres and capsules, and the world
        /// has no meshes where a capsule would need one).
        bool closedFormWorldClearance(int body) const
        {
            return closedFormWorld_[static_cast<std::size_t>(body)] != 0;
        }
        /// Whether exactWorldClearance(body) (exactSelfDistance(a, b)) involves no mesh: closed form, or
        /// FCL's GJK on primitives, cheaper than splitting a motion's segments further.
        bool cheapWorldClearance(int body) const
        {
            return closedFormWorldClearance(body) ||
                   (!worldHasMeshes_ && !meshBody_[static_cast<std::size_t>(body)]);
        }
        bool cheapSelfDistance(int a, int b) const
        {
            return !meshBody_[static_cast<std::size_t>(a)] && !meshBody_[static_cast<std::size_t>(b)];
        }
        /// Smallest robot-world distance at scratch.positions.
        double worldDistance(Scratch& scratch) const;
        std::string describe(const Finding& finding) const;
        /// The cover checker (made on first use when the state check is Fcl).
        const CoverChecker& covers() const;
        /// Counts a finished state check.
        void count(Scratch& scratch, const Finding& finding) const;

        std::shared_ptr<const RobotModel> model_;
        PlanningGroup group_;
        std::shared_ptr<const CollisionWorld> world_;
        GroupStateMapping mapping_;
        StateCheck check_{StateCheck::Covers};

        std::vector<int> boundedGroupVariables_;      ///< group variables with limits
        std::vector<RobotBody> robotBodies_;          ///< every shape of every link, link order
        std::vector<std::pair<int, int>> selfPairs_;  ///< pairs from model.selfCollisionPairs(), one moving
        std::vector<int> movingBodies_;               ///< bodies a group variable moves
        std::vector<int> staticBodies_;               ///< bodies that keep their pose (joints held fixed)
        std::vector<char> bodyMoves_;                 ///< per body
        double padding_{0.0};
        std::vector<WorldPart> worldParts_;
        std::vector<int> partBegin_;  ///< body i's parts: worldParts_[partBegin_[i] .. partBegin_[i + 1])
        std::vector<AxisShape> partAxes_;    ///< per world part: its sphere or capsule (exactWorldClearance)
        std::vector<AxisShape> bodyAxes_;    ///< per body: its own sphere or capsule (exactSelfDistance)
        std::vector<BoxShape> partBoxes_;    ///< per world part: its box, if it is one (exactWorldClearance)
        std::vector<BoxShape> bodyBoxes_;    ///< per body: its own box, if it is one (exactSelfDistance)
        std::vector<AxisShape> partHulls_;   ///< per world part: the capsule around it, if a cylinder
        std::vector<AxisShape> bodyHulls_;   ///< per body: the capsule around it, if a cylinder
        std::vector<char> closedFormWorld_;  ///< per body: closedFormWorldClearance
        std::vector<char> meshBody_;         ///< per body: its shape is a mesh (FCL's BVH)
        bool worldHasMeshes_{false};
        Finding staticFinding_;  ///< collision among static bodies, decided at construction

        std::unique_ptr<const FastKinematics> fast_;  ///< the cover checker's poses (FCL gets the model's)
        mutable std::once_flag coversOnce_;
        mutable std::unique_ptr<const CoverChecker> covers_;

        /// One scratch set kept outside the pool: a single checking thread takes and returns it without the
        /// mutex.
        mutable std::atomic<Scratch*> spare_{nullptr};
        mutable std::mutex poolMutex_;
        mutable std::vector<std::unique_ptr<Scratch>> pool_;
        mutable std::vector<Scratch*> allScratch_;  ///< every scratch set ever made (for the counters)
    };
}  // namespace ompl_mgs
