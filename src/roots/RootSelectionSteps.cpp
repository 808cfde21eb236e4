#include "RootSelectionSteps.h"

#include <ompl_mgs/InputError.h>
#include <ompl_mgs/roots/GoalRootSelector.h>
#include <ompl_mgs/roots/WorkspaceKMeans.h>

#include <algorithm>
#include <string>

namespace ompl_mgs
{
    double secondsSince(std::chrono::steady_clock::time_point begin)
    {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    }

    void requireObstacleGeometry(const std::vector<WorkspaceObstacle>& obstacles, const char* selector)
    {
        for (std::size_t i = 0; i < obstacles.size(); ++i)
            if (!obstacles[i].geometry)
                throw InputError(std::string(selector) + ": obstacle " + std::to_string(i),
                                 "geometry is null");
    }

    std::vector<ompl::base::ScopedState<>> startWithGoalRoots(const RootRequest& request,
                                                              const char* selector, RootSelectionStats& stats)
    {
        if (!request.si || request.start == nullptr)
            throw InputError(selector, "RootRequest needs si and start");
        GoalRootSelector goalSelector;
        std::vector<ompl::base::ScopedState<>> roots = goalSelector.selectRoots(request);
        stats.goalRoots = roots.size();
        return roots;
    }

    AttractorOrder orderAttractors(const WorkspaceAttractors& field, std::size_t startCell, bool withForward,
                                   bool dropGoalCell)
    {
        AttractorOrder order;
        order.cells = field.backwardAttractors();
        order.backwardCount = order.cells.size();
        if (withForward)
            for (std::size_t a : field.forwardAttractors(startCell))
                if (std::find(order.cells.begin(), order.cells.end(), a) == order.cells.end())
                    order.cells.push_back(a);
        // The goal cell is never a backward attractor, so dropping it leaves backwardCount right.
        if (dropGoalCell)
            order.cells.erase(std::remove(order.cells.begin(), order.cells.end(), field.goalCell()),
                              order.cells.end());
        return order;
    }

    void RootCandidates::add(const ompl::base::ScopedState<>& state, const Eigen::Vector3d& position,
                             std::size_t record)
    {
        states_.push_back(state);
        positions_.push_back(position);
        records_.push_back(record);
    }

    std::vector<std::size_t> RootCandidates::appendWithinBudget(std::vector<ompl::base::ScopedState<>>& roots,
                                                                std::size_t maxRoots,
                                                                std::uint32_t seed) const
    {
        const std::size_t budget = maxRoots > roots.size() ? maxRoots - roots.size() : 0;
        std::vector<std::size_t> kept;
        for (std::size_t i : pointsWithinBudget(positions_, budget, seed))
        {
            roots.push_back(states_[i]);
            kept.push_back(records_[i]);
        }
        return kept;
    }

    bool stopRequested(const RootRequest& request, RootSelectionStats& stats)
    {
        if (request.ptc != nullptr && (*request.ptc)())
            stats.stopped = true;
        return stats.stopped;
    }

    void finishStats(RootSelectionStats& stats, std::size_t rootCount,
                     std::chrono::steady_clock::time_point begin)
    {
        stats.rootsReturned = rootCount;
        stats.seconds = secondsSince(begin);
    }
}  // namespace ompl_mgs
