#pragma once
// The search layers of a plan view, read from what a planner exposes after its run (no second run):
// PlannerData (the states of its graph with their tags and parent edges, its counters) and, for MGS, the
// search's sub-graph roots and expansion counts and the workspace root selector's attractors and BFS field.
// Lattice planners put the states they reached into PlannerData; MGS tags them with their sub-graph id.

#include <ompl/base/Planner.h>
#include <ompl/base/PlannerData.h>
#include <ompl_mgs/scene/ProblemContext.h>

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ompl_mgs
{
    /// The root of one MGS sub-graph.
    struct SubGraphRootView
    {
        unsigned int id;
        std::string kind;  ///< "start" (the anchor), "goal" or "root"
        Eigen::Vector3d position;
        bool active;     ///< false once merged into another sub-graph
        int heldBy{-1};  ///< after a merge: the sub-graph that holds the root now (its PlannerData tag)
    };

    struct AttractorView
    {
        Eigen::Vector3d position;  ///< cell centre
        bool forward;              ///< from the forward rollout
        bool valid;                ///< IK found a valid configuration for it
        bool root;                 ///< handed out as a root
    };

    /// The BFS depths of workspace root selection over its grid (cells x fastest, then y, then z).
    struct FieldView
    {
        Eigen::Vector3d lower;
        double resolution{0.0};
        Eigen::Vector3i size{Eigen::Vector3i::Zero()};
        /// Per cell: the depth in steps (at most 32767) | 0x8000 for occupied cells.
        std::vector<std::uint16_t> cells;
        Eigen::Vector3d goal{Eigen::Vector3d::Zero()};
    };

    struct SearchLayers
    {
        /// "subgraph" (MGS tags), "tag" (other planners' tags differ), "order" (one tag: creation order).
        std::string colourBy;
        /// End-effector positions of the PlannerData vertices (x y z each).
        std::vector<float> positions;
        std::vector<std::uint16_t> tags;
        /// Per vertex: the order the planner created it (node id for our lattice planners, else the
        /// vertex index).
        std::vector<std::uint32_t> order;
        /// Per vertex: 1 when expanded. MGS says exactly; other lattice planners: states that are the
        /// parent of another. Empty when the planner does not expand states (sampling planners).
        std::vector<std::uint8_t> expanded;
        std::string expandedSource;  ///< how `expanded` was found, for the legend
        /// With an expansion log (MGS after prepareForView): per vertex the sub-graph that expanded it first
        /// (NOT_EXPANDED_BY when none) and the index of that expansion (NOT_EXPANDED when none); else empty.
        static constexpr std::uint16_t NOT_EXPANDED_BY = 0xffff;
        static constexpr std::uint32_t NOT_EXPANDED = 0xffffffff;
        std::vector<std::uint16_t> expandedBy;
        std::vector<std::uint32_t> expansion;
        /// Parent edges as vertex index pairs (parent, child).
        std::vector<std::uint32_t> edges;
        std::vector<SubGraphRootView> roots;
        std::vector<AttractorView> attractors;
        double voxelSize{0.0};
        std::optional<FieldView> field;
        std::int64_t merges{-1};  ///< MGS's merge count, -1 for other planners
        /// Messages about layers the planner could not fill.
        std::vector<std::string> notes;

        std::size_t stateCount() const { return positions.size() / 3; }
    };

    /// Asks planner to record what the layers need beyond PlannerData; call before solve(). MGS: the
    /// sub-graph and order of every expansion (MgsSettings::logExpansions; the search is unchanged). Other
    /// planners: nothing.
    void prepareForView(ompl::base::Planner& planner);

    /// Reads the layers of planner's last run; data is its PlannerData (getPlannerData already called).
    /// endEffectorLink: a link index of context.robot.
    SearchLayers readSearchLayers(const ProblemContext& context, const ompl::base::Planner& planner,
                                  const ompl::base::PlannerData& data, int endEffectorLink);
}  // namespace ompl_mgs
