#pragma once
// Helpers shared by the MGS tests: run MGS on a GridProblem and check its answer independently
// (path continuity and validity, exact start and goal, reported cost == sum of recomputed edge costs).

#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl_mgs/mgs/MgsSearch.h>
#include <ompl_mgs/planners/MGS.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <vector>

#include "support/GridProblem.h"

namespace ompl_mgs
{
    namespace test
    {
        struct MgsRun
        {
            ompl::base::PlannerStatus status;
            double reportedCost{0.0};
            std::vector<std::vector<double>> states;
            std::size_t expansions{0};
            std::size_t merges{0};
            unsigned int maxExpansionsPerState{0};
        };

        /// The grid tests' MGS parameters: unit resolution, the given moves, exact goals only.
        inline void configureGridMgs(MGS& mgs, const std::vector<MotionPrimitive>& moves, double epsilon,
                                     unsigned int m)
        {
            mgs.setResolution("1");
            mgs.setPrimitives(moves);
            mgs.setGoalThreshold(0.0);
            mgs.setEpsilon(epsilon);
            mgs.setMaxSubgraphs(m);
        }

        inline std::shared_ptr<MGS> makeGridMgs(const GridProblem& problem,
                                                const std::vector<MotionPrimitive>& moves, double epsilon,
                                                unsigned int m)
        {
            auto mgs = std::make_shared<MGS>(problem.si);
            configureGridMgs(*mgs, moves, epsilon, m);
            mgs->setProblemDefinition(problem.pdef);
            mgs->setup();
            return mgs;
        }

        inline std::vector<double> valuesOf(const ompl::base::SpaceInformationPtr& si,
                                            const ompl::base::State* s)
        {
            std::vector<double> v;
            si->getStateSpace()->copyToReals(v, s);
            return v;
        }

        /// Motion checks every 0.095 cells: an odd number of samples on every 8-/26-connected move, so no
        /// sample falls on a move's exact midpoint (which rounds to an off-diagonal cell in mixed directions)
        /// and the checked lattice is exactly the graph gridDijkstra searches.
        constexpr double CHECK_STEP_CELLS = 0.095;

        inline GridProblem makeProblem(const OccupancyGrid& grid, const Cell& start, const Cell& goal)
        {
            return makeGridProblem(grid, start, goal, CHECK_STEP_CELLS);
        }

        /// The cost of one path edge as the planner defines it: a primitive's cost when the move is one,
        /// otherwise costPerLength times its length (connecting and off-lattice edges).
        inline double edgeCost(const std::vector<double>& a, const std::vector<double>& b,
                               const std::vector<MotionPrimitive>& moves)
        {
            double length2 = 0.0;
            double minCostPerLength = std::numeric_limits<double>::infinity();
            for (const auto& p : moves)
            {
                double l2 = 0.0;
                for (int d : p.delta)
                    l2 += double(d) * d;
                minCostPerLength = std::min(minCostPerLength, p.cost / std::sqrt(l2));
            }
            for (std::size_t i = 0; i < a.size(); ++i)
                length2 += (b[i] - a[i]) * (b[i] - a[i]);
            for (const auto& p : moves)
            {
                bool same = true;
                for (std::size_t i = 0; i < a.size() && same; ++i)
                    same = b[i] - a[i] == double(p.delta[i]);
                if (same)
                    return p.cost;
            }
            return minCostPerLength * std::sqrt(length2);
        }

        /// Solves and checks the answer; returns what was found.
        inline MgsRun solveAndCheck(MGS& mgs, const GridProblem& problem,
                                    const std::vector<MotionPrimitive>& moves, double seconds = 20.0)
        {
            MgsRun run;
            run.status = mgs.solve(seconds);
            const MgsSearch* search = mgs.search();
            if (search != nullptr)
            {
                run.expansions = search->stats().expansions;
                run.merges = search->stats().merges;
                for (NodeId id = 0; id < search->nodes().size(); ++id)
                    run.maxExpansionsPerState =
                        std::max(run.maxExpansionsPerState, search->expansionCount(id));
            }
            if (run.status != ompl::base::PlannerStatus::EXACT_SOLUTION)
                return run;
            run.reportedCost = search->solutionCost();
            auto path = problem.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
            REQUIRE(path->getStateCount() >= 1);
            for (std::size_t i = 0; i < path->getStateCount(); ++i)
                run.states.push_back(valuesOf(problem.si, path->getState(i)));
            // Exact start and goal.
            ompl::base::State* s = cellState(problem.si, problem.start);
            ompl::base::State* g = cellState(problem.si, problem.goal);
            CHECK(problem.si->distance(path->getState(0), s) == 0.0);
            CHECK(problem.si->distance(path->getStateCount() ? path->getState(path->getStateCount() - 1) : s,
                                       g) == 0.0);
            problem.si->freeState(s);
            problem.si->freeState(g);
            // Every edge a valid motion; the reported cost is the sum of the edge costs.
            double sum = 0.0;
            for (std::size_t i = 1; i < path->getStateCount(); ++i)
            {
                REQUIRE(problem.si->checkMotion(path->getState(i - 1), path->getState(i)));
                sum += edgeCost(run.states[i - 1], run.states[i], moves);
            }
            CHECK(run.reportedCost == Approx(sum).epsilon(1e-12).margin(1e-9));
            return run;
        }
    }  // namespace test
}  // namespace ompl_mgs
