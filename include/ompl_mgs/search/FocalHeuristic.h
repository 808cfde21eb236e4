#pragma once
// FOCAL's order (parameter focal_heuristic of MGS and FocalSearch), made from the query:
//  - "task_joint": joint distance plus end-effector distance, the metres weighted so that both terms are
//  equal
//    at the start. End-effector distance alone has a plateau wherever the hand is at its goal position but
//    the arm is not; the joint term breaks it.
//  - "task": end-effector distance alone.
//  - "bfs": the workspace BFS distance of the end effector (the paper's baselines' heuristic): it goes around
//    obstacles where the straight end-effector distance leads into them. Needs a WorkspaceDistance; without
//    one it is "task".
//  - "bfs_joint": joint distance plus the BFS distance, weighted as task_joint.
//  - "joint": joint distance (the admissible heuristic itself).
//  - "joint_clear": with a mobile base, joint distance whose base part is the floor distance that keeps the
//    base's turning circle off obstacles where there is room (FocalHeuristicQuery::baseClear); otherwise, and
//    without that distance, "joint" (a list naming both then orders FOCAL once).
//  - "auto" (alone; MGS's default): chosen per query from what the robot has, as measured on our scenarios
//    (docs/mgs.md, "FOCAL's orders per robot"): with a mobile base AUTO_FOCAL_MOBILE_BASE; an arm with a
//    workspace distance "bfs" alone when a search also grows from the goal (a joint term beside it drags the
//    hand off the workspace's way; the goal's search supplies the posture), else AUTO_ANCHOR_ONLY_ARM;
//    without a task space "joint".
// A comma-separated list ("joint,bfs_joint", at most MAX_FOCAL_ORDERS names) orders FOCAL each way at once;
// the searches take the best state of each order in turn (FocalQueue), which keeps the epsilon bound.
// With a mobile base (FocalHeuristicQuery::base) every joint term, "joint" included, takes the base's
// distance through free floor space for its x-y part (BaseAwareJointDistanceHeuristic). For goal regions
// (pose goals) the goal states are IK samples, not the goal: joint distance to one of them is no guide, so
// the *_joint orders use the task-space term alone there.

#include <ompl/base/State.h>
#include <ompl_mgs/lattice/Lattice.h>
#include <ompl_mgs/lattice/TaskSpaceProvider.h>
#include <ompl_mgs/search/Heuristic.h>

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace ompl_mgs
{
    /// The names focal_heuristic accepts (each alone, or several separated by commas).
    const std::vector<std::string>& focalHeuristicNames();
    /// Most names in one focal_heuristic list.
    constexpr std::size_t MAX_FOCAL_ORDERS = 4;
    /// What "auto" is with a mobile base.
    constexpr const char* AUTO_FOCAL_MOBILE_BASE = "joint,joint_clear,bfs,bfs_joint";
    /// What "auto" is for an arm when no search grows from the goal (HeuristicChoice::goalSearch false):
    /// a joint term for the posture "bfs" alone cannot see.
    constexpr const char* AUTO_ANCHOR_ONLY_ARM = "bfs_joint";
    /// The names of a focal_heuristic value, in order ({"auto"} for "auto", which stands alone); throws
    /// InputError(where, ...) naming the known ones for an unknown or empty name, a repeated one, "auto" in a
    /// list, or more than MAX_FOCAL_ORDERS.
    std::vector<std::string> focalHeuristicList(const std::string& text, const std::string& where);
    /// Throws as focalHeuristicList does unless text is a valid focal_heuristic value.
    void checkFocalHeuristicName(const std::string& text, const std::string& where);

    /// The end-effector distance at the start counts as at least this (metres) in the task_joint weight: a
    /// hand that starts at its goal position would otherwise make the task term outweigh the joint term
    /// without bound.
    constexpr double FOCAL_MIN_START_TASK_DISTANCE = 0.1;

    struct FocalHeuristicQuery
    {
        const Lattice* lattice{nullptr};
        /// Cost per joint-space length (PrimitiveSet::costPerLength()), as the admissible heuristic.
        double scale{1.0};
        std::shared_ptr<const TaskSpaceProvider> taskSpace;
        const ompl::base::State* start{nullptr};
        const double* startValues{nullptr};
        std::vector<const ompl::base::State*> goalStates;
        std::vector<const double*> goalValues;  // lattice values of goalStates
        /// The goal states are the goal (GoalState / GoalStates), not samples of a region.
        bool exactGoals{true};
        /// Prepared for this query's goal ("bfs", "bfs_joint"; null: they fall back to the end-effector
        /// distance).
        std::shared_ptr<const WorkspaceDistance> workspace;
        /// A mobile base's floor distance, prepared for the goal's base position (null: plain joint
        /// distance).
        std::shared_ptr<const PlanarBaseDistance> base;
        /// The same, dearer near obstacles ("joint_clear"; null: "joint_clear" is "joint").
        std::shared_ptr<const PlanarBaseDistance> baseClear;
        PlanarBaseDims baseDims;
    };

    /// The heuristic FOCAL orders by (one name of the list); nullptr when that is the admissible heuristic
    /// (name "joint" without a base, or no task-space provider or no goal states). Throws InputError for an
    /// unknown name.
    std::unique_ptr<Heuristic> makeFocalHeuristic(const std::string& name, const FocalHeuristicQuery& query);
}  // namespace ompl_mgs
