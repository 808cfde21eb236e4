#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl_mgs/path/JointWaypoints.h>

#include <stdexcept>

namespace ompl_mgs
{
    namespace
    {
        void appendWrapping(const ompl::base::StateSpace& space, std::vector<bool>& wraps)
        {
            if (dynamic_cast<const ompl::base::SO2StateSpace*>(&space) != nullptr)
            {
                wraps.push_back(true);
                return;
            }
            if (dynamic_cast<const ompl::base::RealVectorStateSpace*>(&space) != nullptr)
            {
                wraps.insert(wraps.end(), space.getDimension(), false);
                return;
            }
            if (const auto* compound = dynamic_cast<const ompl::base::CompoundStateSpace*>(&space))
            {
                for (unsigned int i = 0; i < compound->getSubspaceCount(); ++i)
                    appendWrapping(*compound->getSubspace(i), wraps);
                return;
            }
            throw std::invalid_argument("wrappingDimensions: state space '" + space.getName() +
                                        "' is neither RealVector, SO2 nor a compound of them");
        }
    }  // namespace

    std::vector<bool> wrappingDimensions(const ompl::base::StateSpace& space)
    {
        std::vector<bool> wraps;
        appendWrapping(space, wraps);
        return wraps;
    }

    std::vector<Eigen::VectorXd> jointWaypoints(const ompl::base::StateSpace& space,
                                                const ompl::geometric::PathGeometric& path)
    {
        std::vector<Eigen::VectorXd> waypoints;
        waypoints.reserve(path.getStateCount());
        std::vector<double> reals;
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
        {
            space.copyToReals(reals, path.getState(i));
            waypoints.emplace_back(
                Eigen::Map<const Eigen::VectorXd>(reals.data(), static_cast<Eigen::Index>(reals.size())));
        }
        return waypoints;
    }
}  // namespace ompl_mgs
