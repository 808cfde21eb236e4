#include <ompl_mgs/InputError.h>
#include <ompl_mgs/roots/EndEffectorPositionProvider.h>

ompl_mgs::EndEffectorPositionProvider::EndEffectorPositionProvider(
    std::shared_ptr<const RobotModel> model, const PlanningGroup& group, GroupStateMapping mapping,
    ompl::base::StateSpacePtr space, const std::string& tipLink, const Eigen::Vector3d& pointInTip)
    : model_(std::move(model)),
      mapping_(std::move(mapping)),
      space_(std::move(space)),
      pointInTip_(pointInTip)
{
    if (!model_ || !space_)
        throw InputError("EndEffectorPositionProvider", "robot model and state space are required");
    const std::string& link = tipLink.empty() ? group.tipLink : tipLink;
    tip_ = model_->linkIndex(link);
    if (tip_ < 0)
        throw InputError("EndEffectorPositionProvider: tip link",
                         "unknown link '" + link + "' of robot '" + model_->name() + "'");
    positions_.resize(model_->variableCount());
    linkPoses_.resize(model_->linkCount());
}

Eigen::Vector3d ompl_mgs::EndEffectorPositionProvider::fromFull(const double* positions) const
{
    model_->forwardKinematics(positions, linkPoses_.data());
    return linkPoses_[static_cast<std::size_t>(tip_)] * pointInTip_;
}

Eigen::Vector3d ompl_mgs::EndEffectorPositionProvider::operator()(const ompl::base::State* state) const
{
    mapping_.toFull(*space_, state, positions_.data());
    return fromFull(positions_.data());
}

void ompl_mgs::EndEffectorPositionProvider::endEffectorPosition(const ompl::base::State* state,
                                                                double xyz[3]) const
{
    const Eigen::Vector3d p = (*this)(state);
    xyz[0] = p.x();
    xyz[1] = p.y();
    xyz[2] = p.z();
}
