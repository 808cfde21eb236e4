#pragma once
// Everything one plan view shows, as data: the query, the obstacles and the robot's collision shapes, the
// robot's link poses at the start, the goal and along the path, the search layers and the messages the page
// prints. toJson() is the page's data (and what scripts/plan_figure.py reads); docs/viewer.md describes the
// format. Poses are x y z qx qy qz qw, in the planning frame.

#include <ompl_mgs/view/SearchLayers.h>
#include <ompl_mgs/view/ViewShape.h>

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ompl_mgs
{
    /// The 7 numbers of a pose: x y z qx qy qz qw.
    std::array<double, 7> poseValues(const Eigen::Isometry3d& pose);

    /// A shape placed in its frame (an obstacle in the planning frame, a link shape in its link's frame).
    struct PlacedShape
    {
        std::size_t shape;  ///< index into PlanViewData::shapes
        Eigen::Isometry3d pose{Eigen::Isometry3d::Identity()};
        std::string label;  ///< the object id or the link name, and the model's description
    };

    struct ViewLink
    {
        std::string name;
        int parent{-1};  ///< index of the parent link, -1 for the root
        std::vector<PlacedShape> shapes;
    };

    struct PlanViewData
    {
        /// Format version of toJson(); the page and the scripts check it.
        static constexpr int FORMAT_VERSION = 1;

        std::string robot;
        std::string group;
        std::string planner;
        std::string status;  ///< the planner's status in words
        bool solved{false};  ///< an exact solution: the path reaches the goal
        std::string scene;   ///< file names, as given
        std::string request;
        std::string endEffector;  ///< the link whose positions the search layers and the path trace show
        /// The planner's counters (PlannerData INTEGER properties, name without the type), by name. Times
        /// are left out: the same plan gives the same bytes.
        std::vector<std::pair<std::string, std::string>> counters;
        /// What the page tells the user besides the picture (no path, no obstacles, no meshes, ...).
        std::vector<std::string> notes;

        std::vector<ViewShape> shapes;
        std::vector<PlacedShape> obstacles;
        std::vector<ViewLink> links;
        /// Link poses, 7 floats per link: at the start, at the goal (empty when there is no goal state, e.g.
        /// a pose goal) and per path frame (frames x links x 7; the path densified so the robot moves
        /// smoothly, empty without a path).
        std::vector<float> startPoses;
        std::vector<float> goalPoses;
        std::vector<float> pathPoses;
        /// The path frame of each path state (the planner's waypoints).
        std::vector<std::uint32_t> waypointFrames;
        /// Path frames the validity checker rejects (a path that swings through an obstacle shows it).
        std::vector<std::uint32_t> invalidFrames;
        /// The end effector's position per path frame (x y z).
        std::vector<float> endEffectorPath;
        /// The position a pose goal asks for (when the request has one).
        std::optional<Eigen::Vector3d> goalTarget;

        SearchLayers search;

        std::size_t frameCount() const { return links.empty() ? 0 : pathPoses.size() / (7 * links.size()); }
        /// The data as JSON (deterministic bytes).
        std::string toJson() const;
    };
}  // namespace ompl_mgs
