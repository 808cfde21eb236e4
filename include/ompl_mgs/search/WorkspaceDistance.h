#pragma once
// A distance to the goal through free workspace for the end effector (the paper's baselines' 3D BFS
// heuristic), seen by the search core as an interface: the robot side (roots/WorkspaceGoalField: an occupancy
// grid of the scene, obstacles inflated so that the hand fits, a breadth-first search from the goal's cell)
// implements it, the searches only ask for distances. Finite everywhere, so searches stay complete.

#include <array>
#include <functional>
#include <vector>

namespace ompl_mgs
{
    class WorkspaceDistance
    {
      public:
        virtual ~WorkspaceDistance() = default;
        /// Computes the distance to these goal end-effector positions (a query's goal; the first one when
        /// several are given). Called by the planner inside solve(), so its time is planning time.
        virtual void prepare(const std::vector<std::array<double, 3>>& goals) = 0;
        /// The same, asking stop() now and then: once it says so, gives up and returns false (distance() is
        /// then not to be used). Implementations that take long override it; the planners call this one with
        /// their termination condition.
        virtual bool prepareUntil(const std::vector<std::array<double, 3>>& goals,
                                  const std::function<bool()>& stop)
        {
            (void)stop;
            prepare(goals);
            return true;
        }
        /// Metres through free workspace from an end-effector position to the goal (after prepare()).
        virtual double distance(const double xyz[3]) const = 0;
        /// The length of one step of the distance (its cell size, metres).
        virtual double cellSize() const = 0;
    };
}  // namespace ompl_mgs
