#include <ompl_mgs/scenarios/ScenarioEnvironment.h>

namespace ompl_mgs
{
    Eigen::Vector3d ScenarioBox::sample(ScenarioRandom& random) const
    {
        const double x = random.uniform(lower.x(), upper.x());
        const double y = random.uniform(lower.y(), upper.y());
        const double z = random.uniform(lower.z(), upper.z());
        return {x, y, z};
    }

    bool ScenarioBox::contains(const Eigen::Vector3d& point) const
    {
        return (point.array() >= lower.array()).all() && (point.array() <= upper.array()).all();
    }

    bool ScenarioBox::valid() const
    {
        return (lower.array() <= upper.array()).all();
    }
}  // namespace ompl_mgs
