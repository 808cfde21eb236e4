#pragma once
// Internal to the scene module: the first level of RobotValidityChecker's two-level check.
//
// Robot bodies are sphere covers (SphereCover.h) placed by forward kinematics; the world is a
// WorldDistanceGrid. For each moving body against the world and each self-collision pair it either proves
// the pair apart (every cover sphere clear of it), proves a contact (an inner ball deep in the other body,
// with what FCL needs to see it: see docs/scene.md), or leaves the pair undecided for FCL. All proofs keep
// a margin (kMargin) so that FCL's own tolerance cannot turn them around.
//
// The same tests give clearances: lower bounds on how far each moving body's cover is from the world and
// each self pair's covers from each other, refined only as far as a caller's target needs. With the motion
// coefficients (how far a body can move per unit of each group variable) they certify whole motions.

#include <ompl_mgs/robot/RobotModel.h>
#include <ompl_mgs/robot/SphereCover.h>
#include <ompl_mgs/scene/CollisionWorld.h>
#include <ompl_mgs/scene/WorldDistanceGrid.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "OrientedBox.h"

namespace ompl_mgs
{
    class CoverChecker
    {
      public:
        /// Proofs and certificates keep 10 micrometres from the boundary (FCL's tolerances are about 1e-6).
        static constexpr double kMargin = 1e-5;

        /// One collision shape of the robot as RobotValidityChecker numbers them.
        struct Body
        {
            int link;
            int geometry;
            bool moving;  ///< a group variable moves it
        };

        /// selfPairs: body pairs (at least one moving). padding: the world-side growth of moving bodies
        /// (primitives are grown as RobotValidityChecker grows them; meshes become their coarse spheres
        /// grown by the padding). groupVariables: robot variable indices of the group, in group order.
        CoverChecker(const RobotModel& model, const std::vector<Body>& bodies,
                     const std::vector<std::pair<int, int>>& selfPairs, double padding,
                     std::shared_ptr<const CollisionWorld> world, const std::vector<int>& groupVariables);

        /// Per-thread working memory (sized by prepare, reused by every call).
        struct Work
        {
            std::vector<Eigen::Vector3d> centres;  ///< world centres of every sphere (bounds, coarse, fine)
            std::vector<std::uint64_t> stamps;     ///< centres[i] is current when stamps[i] == stamp
            std::uint64_t stamp{0};
            std::vector<std::pair<int, int>> worldUndecided;  ///< (moving body, obstacle) for FCL
            std::vector<int> selfUndecided;                   ///< self pair indices for FCL
            std::vector<std::uint64_t> obstacleMark;          ///< dedupes worldUndecided per body
            std::uint64_t mark{0};
            std::vector<Eigen::Vector3d> selfLinkCentres, worldLinkCentres;  ///< per check, link bounds
            int lastContactLink{-1}, lastContactPair{-1};  ///< of the last contact a plain check proved
        };
        void prepare(Work& work) const;

        /// Optional inputs and outputs of decide.
        struct Query
        {
            const double* worldTarget{
                nullptr};                       ///< per world entry: refine the clearance up to this (else 0)
            const double* selfTarget{nullptr};  ///< per self pair
            double* worldClearance{nullptr};  ///< per world entry: out, lower bound on the cover's clearance
            double* selfClearance{nullptr};   ///< per self pair: out
            const std::uint8_t* worldActive{nullptr};  ///< entries to test (null: all)
            const std::uint8_t* selfActive{nullptr};
            bool stopAtContact{true};
        };

        /// Tests at the link poses. Returns false when a contact is proven (the state is invalid); otherwise
        /// the pairs it could not decide are in work.worldUndecided and work.selfUndecided (empty: valid).
        bool decide(Work& work, const Eigen::Isometry3d* linkPoses, const Query& query) const;

        /// The clearance of one world entry (self pair) at linkPoses, refined up to target; -infinity after a
        /// proven contact. Undecided pairs it meets are not recorded.
        double worldEntryClearance(Work& work, const Eigen::Isometry3d* linkPoses, std::size_t entry,
                                   double target) const;
        double selfPairClearance(Work& work, const Eigen::Isometry3d* linkPoses, std::size_t pair,
                                 double target) const;
        /// The link poses changed: centres cached for the last ones are stale.
        void forgetCentres(Work& work) const { ++work.stamp; }

        /// World entries: the moving bodies, in body order.
        std::size_t worldEntries() const { return world_.size(); }
        int worldBody(std::size_t entry) const { return world_[entry].body; }
        std::size_t selfPairCount() const { return self_.size(); }
        std::pair<int, int> selfPair(std::size_t pair) const { return {self_[pair].a, self_[pair].b}; }
        /// Per group variable: the most any point of the entry's cover moves per unit of the variable
        /// (world entries), or the most the two covers of a pair move relative to each other (self pairs).
        /// Infinite for variables whose joints cannot be bounded (floating joints).
        const double* worldMotion(std::size_t entry) const { return &worldMotion_[entry * variables_]; }
        const double* selfMotion(std::size_t pair) const { return &selfMotion_[pair * variables_]; }
        std::size_t variables() const { return variables_; }

        /// Local motion bounds (a segment's bound from the poses at its ends). One joint's share of a tree's
        /// bound per unit of group variable `variable` is at most `global`; a joint that turns the tree about
        /// an axis (slot `axis`, else -1) moves it at most multiplier times the tree's bound sphere's distance
        /// from that axis, which along a segment changes by no more than the later joints of the path move
        /// the tree.
        struct MotionTerm
        {
            int variable;  ///< group index
            int axis;
            double global;
            double multiplier;
        };
        /// A tree's terms [begin, end) in path order (the root's joint first).
        struct TermSpan
        {
            int tree;
            int begin, end;
        };
        /// An axis a joint turns about: through the child link's origin, along axis (child link frame).
        struct Axis
        {
            int childLink;
            Eigen::Vector3d axis;
        };
        const std::vector<MotionTerm>& motionTerms() const { return terms_; }
        const std::vector<Axis>& motionAxes() const { return axes_; }
        /// Terms of the tree's whole path: a world entry's bound.
        TermSpan worldTerms(std::size_t entry) const
        {
            const int tree = world_[entry].tree;
            return {tree, treeTerms_[static_cast<std::size_t>(tree)].first,
                    treeTerms_[static_cast<std::size_t>(tree)].second};
        }
        /// A self pair's bound: the terms of each side's joints the other side does not have.
        const std::pair<TermSpan, TermSpan>& selfTerms(std::size_t pair) const { return selfTerms_[pair]; }
        /// Per term, how far the later joints of its tree's path can move the tree over a whole motion of
        /// steps (per group variable, absolute): out[motionTerms().size()].
        void motionSuffix(const double* steps, double* out) const;
        /// Per term of tree t about an axis: the greatest distance of the tree's bound sphere from the axis
        /// at linkPoses: out[q] for q in treeTerms(t) (others untouched).
        void treeLevers(int tree, const Eigen::Isometry3d* linkPoses, double* out) const;
        /// The most a point of part's tree can move per unit of segment length over a segment (span, a
        /// fraction of the motion of steps) between two states with levers l0 and l1 (treeLevers): each
        /// rotation's share is the lever at the nearer end plus what the later joints of the path can move
        /// the tree along the segment (span * suffix; a point's distance from an axis changes no faster than
        /// the point moves relative to it), when that is below its global bound.
        double localMotion(const TermSpan& part, const double* l0, const double* l1, const double* steps,
                           const double* suffix, double span) const;
        /// Every tree's terms (empty for trees no entry uses).
        std::pair<int, int> treeTerms(int tree) const { return treeTerms_[static_cast<std::size_t>(tree)]; }
        std::size_t treeCount() const { return trees_.size(); }
        /// The tree's bound sphere in its link's frame, and the link.
        const CoverSphere& treeBound(int tree) const { return trees_[static_cast<std::size_t>(tree)].bound; }
        int treeLink(int tree) const { return trees_[static_cast<std::size_t>(tree)].link; }
        const WorldDistanceGrid& grid() const { return *grid_; }

      private:
        /// A body's spheres in its link's frame: the bound, coarse spheres [coarseBegin, coarseEnd), each
        /// coarse sphere's fine children [fineBegin[c], fineBegin[c + 1]) in fine_ (none: a leaf), and
        /// (meshes) surface points [surfaceBegin, surfaceEnd).
        struct Tree
        {
            int link;
            BodyCover::Interior interior;
            bool convex;            ///< a convex solid (primitives), needed for self-pair contact proofs
            bool connectedSurface;  ///< a mesh whose triangles are one connected piece
            CoverSphere bound;
            int boundSlot;  ///< index into Work::centres
            int coarseBegin, coarseEnd;
            int surfaceBegin, surfaceEnd;
            bool hasBox;
            OrientedBox box;  ///< link frame
        };
        struct WorldEntry
        {
            int body;
            int tree;
        };
        struct SelfEntry
        {
            int a, b;          ///< bodies
            int treeA, treeB;  ///< their (unpadded) trees
            bool provable;     ///< a contact between them can be proven (see selfContact)
        };
        /// A sphere around every tree of one link (world trees, or self trees), for the first test.
        struct LinkBound
        {
            int link;
            CoverSphere bound;
            int slot;
            int first, last;  ///< world: entries [first, last); self: unused
        };
        /// An enabled link pair and its self entries [first, last).
        struct LinkPair
        {
            int boundA, boundB;  ///< indices into selfLinks_
            int first, last;
        };

        int addTree(const BodyCover& cover, const Eigen::Isometry3d& origin, int link, bool convex);
        /// A bound around the trees (of one link) and its slot.
        LinkBound linkBound(const std::vector<int>& trees);
        /// World centre of a sphere slot (cached per check).
        __attribute__((always_inline)) const Eigen::Vector3d& centre(Work& work, int slot,
                                                                     const Eigen::Isometry3d& pose,
                                                                     const Eigen::Vector3d& local) const
        {
            const auto i = static_cast<std::size_t>(slot);
            if (work.stamps[i] != work.stamp)
            {
                work.centres[i] = pose.linear() * local + pose.translation();
                work.stamps[i] = work.stamp;
            }
            return work.centres[i];
        }
        /// Clearance of a world entry, or -infinity after a proven contact.
        double worldClearance(Work& work, const Eigen::Isometry3d* linkPoses, std::size_t entry,
                              double target) const;
        /// Clearance of a self pair (+infinity when it is clearly apart and !wantClearance), or -infinity
        /// after a proven contact.
        double selfClearance(Work& work, const Eigen::Isometry3d* linkPoses, std::size_t pair, double target,
                             bool wantClearance) const;
        /// A proven contact of inner ball (c, inner) of tree t with obstacle o.
        bool worldContact(const Tree& t, const Eigen::Vector3d& boundCentre, const Eigen::Vector3d& c,
                          double inner, int obstacle) const;
        /// A proven contact of inner balls of trees ta and tb (centres ca, cb).
        bool selfContact(Work& work, const Eigen::Isometry3d* linkPoses, const Tree& ta, const Tree& tb,
                         const Eigen::Vector3d& ca, double innerA, const Eigen::Vector3d& cb,
                         double innerB) const;
        /// Mesh a's triangles cross closed mesh b's: a surface point of a lies deep in an inner ball of b,
        /// another lies beyond b's bound, and a's triangles are connected.
        bool meshCrossesMesh(Work& work, const Eigen::Isometry3d* linkPoses, const Tree& a,
                             const Tree& b) const;
        /// Whether a surface point of a lies deep in an inner ball of b; beyond: whether one lies outside b's
        /// bound.
        bool surfaceInside(Work& work, const Eigen::Isometry3d* linkPoses, const Tree& a, const Tree& b,
                           bool& beyond) const;
        /// A contact proven by surface points (see surfaceInside, meshCrossesMesh).
        bool surfaceContact(Work& work, const Eigen::Isometry3d* linkPoses, const Tree& ta,
                            const Tree& tb) const;
        /// A convex solid crosses closed mesh b's triangles: one of its inner balls reaches beyond b's bound.
        bool solidLeavesMesh(Work& work, const Eigen::Isometry3d* linkPoses, const Tree& solid,
                             const Tree& mesh) const;
        /// The tree's box placed by pose.
        static OrientedBox placed(const Tree& t, const Eigen::Isometry3d& pose);
        /// Lower bound on the distance from a tree's box (placed) to obstacle o.
        double boxGap(const OrientedBox& box, int obstacle) const;
        void computeMotionBounds(const RobotModel& model, const std::vector<int>& groupVariables);

        std::shared_ptr<const CollisionWorld> worldBodies_;
        std::unique_ptr<const WorldDistanceGrid> grid_;
        std::vector<Tree> trees_;
        std::vector<CoverSphere> coarse_;
        std::vector<int> coarseSlot_;
        std::vector<int> fineBegin_;  ///< coarse_.size() + 1
        std::vector<double> childReach_;  ///< per coarse sphere: radius about its centre enclosing its children
        std::vector<CoverSphere> fine_;
        std::vector<int> fineSlot_;
        std::vector<Eigen::Vector3d> surface_;  ///< surface points of mesh trees, link frames
        std::vector<int> surfaceSlot_;
        std::vector<LinkBound> worldLinks_;  ///< moving links; their world entries are contiguous
        std::vector<LinkBound> selfLinks_;
        std::vector<LinkPair> linkPairs_;
        std::vector<OrientedBox> obstacleBoxes_;  ///< per obstacle, its bounding box
        int slots_{0};
        std::vector<WorldEntry> world_;
        std::vector<SelfEntry> self_;
        std::vector<int> selfTreeOfBody_;  ///< per body
        std::size_t variables_{0};
        std::vector<double> worldMotion_, selfMotion_;
        std::vector<MotionTerm> terms_;
        std::vector<Axis> axes_;
        std::vector<std::pair<int, int>> treeTerms_;  ///< per tree: [first, last) in terms_
        std::vector<std::pair<TermSpan, TermSpan>> selfTerms_;
    };
}  // namespace ompl_mgs
