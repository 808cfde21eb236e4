#include <ompl_mgs/InputError.h>
#include <ompl_mgs/PortableRandom.h>
#include <ompl_mgs/scene/PoseGoal.h>

#include <algorithm>
#include <cmath>

namespace
{
    const double PI = 3.14159265358979323846;
}

ompl_mgs::PoseGoal::PoseGoal(const ompl::base::SpaceInformationPtr& si,
                             std::shared_ptr<const RobotModel> model, const PlanningGroup& group,
                             GroupStateMapping mapping, PoseGoalRegion region, const ompl::base::State* start,
                             PoseGoalOptions options)
    : ompl::base::GoalSampleableRegion(si),
      model_(std::move(model)),
      group_(group),
      mapping_(std::move(mapping)),
      region_(std::move(region)),
      options_(options),
      link_(model_ ? model_->linkIndex(region_.link) : -1),
      rng_(options.seed),
      ik_(model_, group, region_.link, region_.pointInLink, options.ik),
      work_(nullptr)
{
    const std::string where = "pose goal on link '" + region_.link + "'";
    if (link_ < 0)
        throw InputError(where, "unknown link");
    if (start == nullptr)
        throw InputError(where, "a start state is needed to seed the goal sampler");
    double smallest = 0.0;
    if (region_.shape == PoseGoalRegion::Shape::Sphere)
    {
        if (!(region_.radius > 0.0))
            throw InputError(where, "the position region's radius must be positive");
        smallest = region_.radius;
    }
    else if (region_.shape == PoseGoalRegion::Shape::Box)
    {
        if (!(region_.halfExtents.array() > 0.0).all())
            throw InputError(where, "the position region's box must have positive sides");
        smallest = region_.halfExtents.minCoeff();
    }
    if (region_.orientationConstrained && !(region_.orientationTolerance.array() >= 0.0).all())
        throw InputError(where, "orientation tolerances must be >= 0");
    // IK aims at the region's centre: its tolerance must keep the answer well inside the region.
    DifferentialIKOptions ikOptions = options.ik;
    if (smallest > 0.0)
        ikOptions.positionTolerance = std::min(ikOptions.positionTolerance, 0.5 * smallest);
    if (region_.orientationConstrained)
        ikOptions.orientationTolerance =
            std::min(ikOptions.orientationTolerance, 0.9 * region_.orientationTolerance.minCoeff());
    ik_.setOptions(ikOptions);
    region_.orientation.normalize();

    startPositions_.resize(model_->variableCount());
    mapping_.toFull(*si->getStateSpace(), start, startPositions_.data());
    scratch_ = startPositions_;
    linkPoses_.resize(model_->linkCount());
    work_ = si->allocState();
    setThreshold(0.0);
}

ompl_mgs::PoseGoal::~PoseGoal()
{
    if (work_ != nullptr)
        si_->freeState(work_);
}

double ompl_mgs::PoseGoal::positionExcess(const Eigen::Vector3d& p) const
{
    const Eigen::Vector3d local = region_.regionPose.inverse() * p;
    switch (region_.shape)
    {
        case PoseGoalRegion::Shape::Sphere:
            return std::max(0.0, local.norm() - region_.radius);
        case PoseGoalRegion::Shape::Box:
            return (local.cwiseAbs() - region_.halfExtents).cwiseMax(0.0).norm();
        case PoseGoalRegion::Shape::Unconstrained:
            break;
    }
    return 0.0;
}

double ompl_mgs::PoseGoal::orientationExcess(const Eigen::Matrix3d& rotation) const
{
    if (!region_.orientationConstrained)
        return 0.0;
    const Eigen::AngleAxisd error(region_.orientation.toRotationMatrix().transpose() * rotation);
    const Eigen::Vector3d rotationVector = error.angle() * error.axis();
    return (rotationVector.cwiseAbs() - region_.orientationTolerance).cwiseMax(0.0).norm();
}

double ompl_mgs::PoseGoal::excess(const ompl::base::State* st) const
{
    mapping_.toFull(*si_->getStateSpace(), st, scratch_.data());
    model_->forwardKinematics(scratch_.data(), linkPoses_.data());
    const Eigen::Isometry3d& pose = linkPoses_[static_cast<std::size_t>(link_)];
    return positionExcess(pose * region_.pointInLink) + orientationExcess(pose.linear());
}

double ompl_mgs::PoseGoal::distanceGoal(const ompl::base::State* st) const
{
    std::lock_guard<std::mutex> lock(mutex_);
    return excess(st);
}

bool ompl_mgs::PoseGoal::isSatisfied(const ompl::base::State* st) const
{
    return distanceGoal(st) <= 0.0;
}

bool ompl_mgs::PoseGoal::isSatisfied(const ompl::base::State* st, double* distance) const
{
    const double d = distanceGoal(st);
    if (distance != nullptr)
        *distance = d;
    return d <= 0.0;
}

bool ompl_mgs::PoseGoal::findNext() const
{
    const ompl::base::StateSpace& space = *si_->getStateSpace();
    Eigen::Isometry3d target = region_.regionPose;
    if (region_.orientationConstrained)
        target.linear() = region_.orientation.toRotationMatrix();
    while (attempts_ < options_.maxAttempts)
    {
        std::vector<double>& q = scratch_;
        q = startPositions_;
        if (attempts_ > 0)
            for (int v : group_.variables)
            {
                const std::size_t i = static_cast<std::size_t>(v);
                const bool bounded = model_->variableBounded(i);
                const double lo = bounded ? model_->variableLower(i) : -PI;
                const double hi = bounded ? model_->variableUpper(i) : PI;
                q[i] = lo + uniformUnit(rng_) * (hi - lo);
            }
        ++attempts_;
        if (region_.shape == PoseGoalRegion::Shape::Unconstrained && !region_.orientationConstrained)
        {
            // No constraint at all: any valid seed is a goal state.
        }
        else
        {
            const DifferentialIKResult r =
                region_.shape == PoseGoalRegion::Shape::Unconstrained
                    ? DifferentialIKResult{}
                    : (region_.orientationConstrained ? ik_.solvePose(target, q.data())
                                                      : ik_.solvePosition(target.translation(), q.data()));
            if (region_.shape != PoseGoalRegion::Shape::Unconstrained && !r.success)
                continue;
        }
        mapping_.fromFull(space, q.data(), work_);
        si_->enforceBounds(work_);  // wraps continuous joints back into range
        if (!si_->satisfiesBounds(work_) || excess(work_) > 0.0 || !si_->isValid(work_))
            continue;
        mapping_.toFull(space, work_, q.data());
        const bool duplicate = std::any_of(
            found_.begin(), found_.end(),
            [&](const std::vector<double>& f)
            {
                for (int v : group_.variables)
                    if (std::abs(f[static_cast<std::size_t>(v)] - q[static_cast<std::size_t>(v)]) > 1e-6)
                        return false;
                return true;
            });
        if (duplicate)
            continue;
        found_.push_back(q);
        return true;
    }
    return false;
}

unsigned int ompl_mgs::PoseGoal::maxSampleCount() const
{
    std::lock_guard<std::mutex> lock(mutex_);
    if (found_.empty())
        findNext();
    return found_.empty() ? 0u : options_.maxSamples;
}

std::size_t ompl_mgs::PoseGoal::samplesFound() const
{
    std::lock_guard<std::mutex> lock(mutex_);
    return found_.size();
}

void ompl_mgs::PoseGoal::sampleGoal(ompl::base::State* st) const
{
    std::lock_guard<std::mutex> lock(mutex_);
    if (next_ >= found_.size() && found_.size() < options_.maxSamples)
        findNext();
    if (found_.empty())
    {
        // Callers are told by maxSampleCount() == 0 not to ask; the start is the least harmful answer.
        mapping_.fromFull(*si_->getStateSpace(), startPositions_.data(), st);
        return;
    }
    mapping_.fromFull(*si_->getStateSpace(), found_[next_ % found_.size()].data(), st);
    ++next_;
}

ompl_mgs::PoseGoalRegion ompl_mgs::PoseGoal::regionFromConstraints(const GoalConstraints& goal,
                                                                   const RobotModel& model,
                                                                   const std::vector<double>& startPositions,
                                                                   const std::string& where)
{
    auto frame = [&](const std::string& frameId, const std::string& field)
    {
        if (frameId.empty() || frameId == model.linkName(0))
            return Eigen::Isometry3d(Eigen::Isometry3d::Identity());
        const int link = model.linkIndex(frameId);
        if (link < 0 || startPositions.size() != model.variableCount())
            throw InputError(where + "." + field + ".header.frame_id", "unknown frame '" + frameId + "'");
        std::vector<Eigen::Isometry3d> poses(model.linkCount());
        model.forwardKinematics(startPositions.data(), poses.data());
        return poses[static_cast<std::size_t>(link)];
    };
    PoseGoalRegion region;
    region.shape = PoseGoalRegion::Shape::Unconstrained;
    if (!goal.positionConstraints.empty())
    {
        const PositionConstraint& pc = goal.positionConstraints.front();
        const std::string field = where + ".position_constraints[0]";
        if (model.linkIndex(pc.linkName) < 0)
            throw InputError(field + ".link_name", "unknown link '" + pc.linkName + "'");
        if (pc.regionPrimitives.empty() || pc.regionPoses.empty())
            throw InputError(field + ".constraint_region", "needs a primitive and its pose");
        region.link = pc.linkName;
        region.pointInLink = pc.targetPointOffset;
        region.regionPose =
            frame(pc.frameId, "position_constraints[0]") * pc.regionPoses.front().toIsometry();
        const SolidPrimitive& primitive = pc.regionPrimitives.front();
        const std::string dims = field + ".constraint_region.primitives[0].dimensions";
        if (primitive.type == SolidPrimitive::Type::Sphere)
        {
            if (primitive.dimensions.size() < 1 || !(primitive.dimensions[0] > 0.0))
                throw InputError(dims, "a sphere needs a positive radius");
            region.shape = PoseGoalRegion::Shape::Sphere;
            region.radius = primitive.dimensions[0];
        }
        else if (primitive.type == SolidPrimitive::Type::Box)
        {
            if (primitive.dimensions.size() < 3 ||
                !(primitive.dimensions[0] > 0.0 && primitive.dimensions[1] > 0.0 &&
                  primitive.dimensions[2] > 0.0))
                throw InputError(dims, "a box needs three positive sides");
            region.shape = PoseGoalRegion::Shape::Box;
            region.halfExtents = 0.5 * Eigen::Vector3d(primitive.dimensions[0], primitive.dimensions[1],
                                                       primitive.dimensions[2]);
        }
        else
            throw InputError(field + ".constraint_region.primitives[0].type",
                             "only sphere and box position regions are supported");
    }
    if (!goal.orientationConstraints.empty())
    {
        const OrientationConstraint& oc = goal.orientationConstraints.front();
        const std::string field = where + ".orientation_constraints[0]";
        if (model.linkIndex(oc.linkName) < 0)
            throw InputError(field + ".link_name", "unknown link '" + oc.linkName + "'");
        if (!region.link.empty() && region.link != oc.linkName)
            throw InputError(
                field + ".link_name",
                "'" + oc.linkName + "' differs from the position constraint's '" + region.link + "'");
        region.link = oc.linkName;
        region.orientationConstrained = true;
        region.orientation = Eigen::Quaterniond(frame(oc.frameId, "orientation_constraints[0]").linear() *
                                                oc.orientation.toRotationMatrix());
        region.orientationTolerance =
            Eigen::Vector3d(oc.absoluteXAxisTolerance, oc.absoluteYAxisTolerance, oc.absoluteZAxisTolerance)
                .cwiseAbs();
    }
    if (region.link.empty())
        throw InputError(where, "a pose goal needs a position or an orientation constraint");
    return region;
}

ompl_mgs::ProblemContext::PoseGoalFactory ompl_mgs::makePoseGoalFactory(PoseGoalOptions options)
{
    return [options](const ProblemContext& context, std::size_t goalIndex) -> ompl::base::GoalPtr
    {
        const std::string where =
            (context.requestFile.empty() ? std::string("request") : context.requestFile) +
            ": goal_constraints[" + std::to_string(goalIndex) + "]";
        if (goalIndex >= context.request.goals.size())
            throw InputError(where, "no such goal");
        const PoseGoalRegion region = PoseGoal::regionFromConstraints(
            context.request.goals[goalIndex], *context.robot, context.startPositions, where);
        return std::make_shared<PoseGoal>(context.si, context.robot, context.group,
                                          context.checker->mapping(), region, context.start.get(), options);
    };
}
