#pragma once
// Pluggable cost-to-go estimates over OMPL states. Planners call estimate() once per generated node
// (the value is cached by the caller), through a virtual call rather than a std::function per successor.
//  - JointDistanceHeuristic: joint-space Euclidean distance to the nearest goal state, times a scale
//    (PrimitiveSet::costPerLength(): 1 for length costs, 1 / longest primitive for uniform costs),
//    admissible.
//  - TaskSpaceHeuristic: end-effector distance to the nearest goal position (a TaskSpaceProvider), times a
//    scale; usually inadmissible, meant for FOCAL.
//  - GoalDistanceHeuristic: GoalRegion::distanceGoal times a scale, for goals without goal states.
//  - FunctionHeuristic: any user function of the state.
//  - WorkspaceDistanceHeuristic: the workspace BFS distance of the end effector to the goal, in cells (one
//  cell
//    per primitive, the paper's baselines' unit), times a scale; inadmissible, for FOCAL and weighted A*.
//  - BaseAwareJointDistanceHeuristic: joint distance with a mobile base's straight x-y part replaced by its
//    distance through free floor space (PlanarBaseDistance); inadmissible (grid paths), for FOCAL.
//  - WeightedSumHeuristic: a + weight x b (e.g. joint distance plus end-effector distance), for FOCAL.

#include <ompl/base/State.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl_mgs/lattice/Lattice.h>
#include <ompl_mgs/lattice/TaskSpaceProvider.h>
#include <ompl_mgs/search/PlanarBaseDistance.h>
#include <ompl_mgs/search/WorkspaceDistance.h>

#include <array>
#include <functional>
#include <memory>
#include <vector>

namespace ompl_mgs
{
    class Heuristic
    {
      public:
        virtual ~Heuristic() = default;
        /// Estimate for a node; state and values (lattice order) describe the same point.
        virtual double estimate(const ompl::base::State* state, const double* values) const = 0;
    };

    class JointDistanceHeuristic : public Heuristic
    {
      public:
        JointDistanceHeuristic(const Lattice& lattice, double scale) : lattice_(lattice), scale_(scale) {}
        void addGoal(const double* values);
        double estimate(const ompl::base::State* state, const double* values) const override;

      private:
        const Lattice& lattice_;
        double scale_;
        std::vector<double> goals_;  // flat, lattice dimension per goal
    };

    class BaseAwareJointDistanceHeuristic : public Heuristic
    {
      public:
        /// goal: lattice values of the goal (base prepared for its x and y).
        BaseAwareJointDistanceHeuristic(const Lattice& lattice, double scale, PlanarBaseDims dims,
                                        std::shared_ptr<const PlanarBaseDistance> base, const double* goal);
        double estimate(const ompl::base::State* state, const double* values) const override;

      private:
        const Lattice& lattice_;
        double scale_;
        PlanarBaseDims dims_;
        std::shared_ptr<const PlanarBaseDistance> base_;
        std::vector<double> goal_;
    };

    class TaskSpaceHeuristic : public Heuristic
    {
      public:
        TaskSpaceHeuristic(std::shared_ptr<const TaskSpaceProvider> provider, double scale)
            : provider_(std::move(provider)), scale_(scale)
        {
        }
        void addGoal(const ompl::base::State* goal);
        double estimate(const ompl::base::State* state, const double* values) const override;

      private:
        std::shared_ptr<const TaskSpaceProvider> provider_;
        double scale_;
        std::vector<std::array<double, 3>> goals_;
    };

    class WorkspaceDistanceHeuristic : public Heuristic
    {
      public:
        /// distance must be prepared for the query's goal.
        WorkspaceDistanceHeuristic(std::shared_ptr<const TaskSpaceProvider> provider,
                                   std::shared_ptr<const WorkspaceDistance> distance, double scale)
            : provider_(std::move(provider)), distance_(std::move(distance)), scale_(scale)
        {
        }
        double estimate(const ompl::base::State* state, const double* values) const override;

      private:
        std::shared_ptr<const TaskSpaceProvider> provider_;
        std::shared_ptr<const WorkspaceDistance> distance_;
        double scale_;
    };

    class GoalDistanceHeuristic : public Heuristic
    {
      public:
        GoalDistanceHeuristic(const ompl::base::GoalRegion* goal, double scale) : goal_(goal), scale_(scale)
        {
        }
        double estimate(const ompl::base::State* state, const double* values) const override;

      private:
        const ompl::base::GoalRegion* goal_;
        double scale_;
    };

    class FunctionHeuristic : public Heuristic
    {
      public:
        explicit FunctionHeuristic(std::function<double(const ompl::base::State*)> fn) : fn_(std::move(fn)) {}
        double estimate(const ompl::base::State* state, const double* values) const override;

      private:
        std::function<double(const ompl::base::State*)> fn_;
    };

    class WeightedSumHeuristic : public Heuristic
    {
      public:
        WeightedSumHeuristic(std::unique_ptr<Heuristic> a, std::unique_ptr<Heuristic> b, double weight)
            : a_(std::move(a)), b_(std::move(b)), weight_(weight)
        {
        }
        double estimate(const ompl::base::State* state, const double* values) const override
        {
            return a_->estimate(state, values) + weight_ * b_->estimate(state, values);
        }

      private:
        std::unique_ptr<Heuristic> a_;
        std::unique_ptr<Heuristic> b_;
        double weight_;
    };
}  // namespace ompl_mgs
