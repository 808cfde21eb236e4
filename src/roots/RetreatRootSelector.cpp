#include <ompl_mgs/InputError.h>
#include <ompl_mgs/roots/GoalRootSelector.h>
#include <ompl_mgs/roots/RetreatRootSelector.h>

#include <chrono>
#include <cmath>

namespace ompl_mgs
{
    namespace
    {
        bool stopRequested(const RootRequest& request)
        {
            return request.ptc != nullptr && (*request.ptc)();
        }
    }  // namespace

    DifferentialIKOptions retreatIkOptions()
    {
        DifferentialIKOptions options;
        options.limitAvoidanceGain = 0.0;
        options.positionTolerance = 3e-3;
        options.orientationTolerance = 3e-2;
        return options;
    }

    RetreatRootSelector::RetreatRootSelector(std::shared_ptr<const RobotModel> model,
                                             const PlanningGroup& group, GroupStateMapping mapping,
                                             RetreatRootSettings settings, const std::string& tipLink)
        : model_(std::move(model)),
          mapping_(std::move(mapping)),
          settings_(std::move(settings)),
          ik_(model_, group, tipLink, Eigen::Vector3d::Zero(), settings_.ik)
    {
        const std::string where = "RetreatRootSelector";
        if (!(settings_.step > 0.0) || !std::isfinite(settings_.step))
            throw InputError(where + ": step", "must be a positive number of metres");
        if (!(settings_.distance >= settings_.step) || !std::isfinite(settings_.distance))
            throw InputError(where + ": distance", "must be a finite number of metres >= step");
        if (!(settings_.minimumDistance >= 0.0) || settings_.minimumDistance > settings_.distance)
            throw InputError(where + ": minimumDistance", "must be in [0, distance]");
        if (!(settings_.approachAxis.norm() > 1e-9) || !settings_.approachAxis.allFinite())
            throw InputError(where + ": approachAxis", "must be a non-zero vector");
        settings_.approachAxis.normalize();
    }

    bool RetreatRootSelector::walk(const RootRequest& request, const ompl::base::State* source,
                                   const Eigen::Isometry3d& origin, const Eigen::Vector3d& direction,
                                   RetreatRecord& record, ompl::base::ScopedState<>& root)
    {
        const ompl::base::SpaceInformation& si = *request.si;
        const ompl::base::StateSpace& space = *si.getStateSpace();
        std::vector<double> positions(model_->variableCount());
        mapping_.toFull(space, source, positions.data());  // the IK's first seed

        const auto steps = static_cast<std::size_t>(std::floor(settings_.distance / settings_.step + 1e-9));
        std::vector<ompl::base::ScopedState<>> walked;
        ompl::base::ScopedState<> current(si.getStateSpace());
        const ompl::base::State* previous = source;
        for (std::size_t k = 1; k <= steps && !stopRequested(request); ++k)
        {
            Eigen::Isometry3d target = origin;
            target.translation() += direction * (settings_.step * static_cast<double>(k));
            if (!ik_.solvePose(target, positions.data()).success)
                break;
            mapping_.fromFull(space, positions.data(), current.get());
            if (!si.satisfiesBounds(current.get()) || !si.isValid(current.get()) ||
                !si.checkMotion(previous, current.get()))
                break;
            walked.push_back(current);
            previous = walked.back().get();
        }
        record.reached = settings_.step * static_cast<double>(walked.size());

        // The farthest state whose straight motion from the source is free: what a merge will check.
        const auto shortest =
            static_cast<std::size_t>(std::ceil(settings_.minimumDistance / settings_.step - 1e-9));
        for (std::size_t k = walked.size(); k >= std::max<std::size_t>(shortest, 1); --k)
        {
            if (stopRequested(request))
                return false;
            if (si.checkMotion(source, walked[k - 1].get()))
            {
                root = walked[k - 1];
                record.used = settings_.step * static_cast<double>(k);
                return true;
            }
        }
        return false;
    }

    std::vector<ompl::base::ScopedState<>> RetreatRootSelector::selectRoots(const RootRequest& request)
    {
        const auto begin = std::chrono::steady_clock::now();
        if (!request.si || request.start == nullptr)
            throw InputError("RetreatRootSelector", "RootRequest::si and start must be set");
        records_.clear();
        RootSelectionStats stats;
        std::vector<ompl::base::ScopedState<>> roots = GoalRootSelector().selectRoots(request);
        stats.goalRoots = roots.size();

        // Goals first (a goal deep inside something is the harder end to leave), then the start. Copies:
        // roots grows below, which moves its states.
        const std::vector<ompl::base::ScopedState<>> goals = roots;
        std::vector<std::pair<const ompl::base::State*, bool>> sources;
        for (const auto& goal : goals)
            sources.emplace_back(goal.get(), false);
        if (settings_.fromStart)
            sources.emplace_back(request.start, true);

        std::vector<double> positions(model_->variableCount());
        for (const auto& [source, fromStart] : sources)
        {
            mapping_.toFull(*request.si->getStateSpace(), source, positions.data());
            const Eigen::Isometry3d origin = ik_.controlledPose(positions.data());
            const Eigen::Vector3d back = -(origin.linear() * settings_.approachAxis);
            std::vector<Eigen::Vector3d> directions{back};
            if (settings_.worldAxes)
                for (const Eigen::Vector3d& axis :
                     {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(1, 0, 0),
                      Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(0, 1, 0)})
                    if (axis.dot(back) < 0.99)  // not the approach line again
                        directions.push_back(axis);
            for (const Eigen::Vector3d& direction : directions)
            {
                if (roots.size() >= request.maxRoots || stopRequested(request))
                    break;
                RetreatRecord record{fromStart, direction};
                ompl::base::ScopedState<> root(request.si->getStateSpace());
                if (walk(request, source, origin, direction, record, root))
                    roots.push_back(root);
                records_.push_back(record);
            }
        }
        stats.stopped = stopRequested(request);
        stats.attractorsValid = roots.size() - stats.goalRoots;
        stats.rootsReturned = roots.size();
        stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        stats_ = stats;
        return roots;
    }
}  // namespace ompl_mgs
