#include <ompl_mgs/InputError.h>
#include <ompl_mgs/scenarios/ScenarioSceneBuilder.h>

#include <cmath>
#include <utility>

namespace ompl_mgs
{
    namespace
    {
        Eigen::Vector3d roundVector(const Eigen::Vector3d& v)
        {
            return {ScenarioSceneBuilder::roundLength(v.x()), ScenarioSceneBuilder::roundLength(v.y()),
                    ScenarioSceneBuilder::roundLength(v.z())};
        }
    }  // namespace

    ScenarioSceneBuilder::ScenarioSceneBuilder(std::string sceneName, std::string frameId)
        : frameId_(std::move(frameId))
    {
        scene_.name = std::move(sceneName);
    }

    double ScenarioSceneBuilder::roundLength(double v)
    {
        const double r = std::round(v * 1000.0) / 1000.0;
        return r == 0.0 ? 0.0 : r;  // no -0 in the files
    }

    SceneObject& ScenarioSceneBuilder::object(const std::string& id)
    {
        for (SceneObject& o : scene_.objects)
            if (o.id == id)
                return o;
        SceneObject created;
        created.id = id;
        created.frameId = frameId_;
        scene_.objects.push_back(std::move(created));
        return scene_.objects.back();
    }

    void ScenarioSceneBuilder::addBox(const std::string& id, const Eigen::Vector3d& center,
                                      const Eigen::Vector3d& size, double yaw)
    {
        const Eigen::Vector3d roundedSize = roundVector(size);
        if (!(roundedSize.array() > 0.0).all())
            throw InputError("scenario " + scene_.name + ": object " + id, "box with a non-positive size");
        SolidPrimitive box;
        box.type = SolidPrimitive::Type::Box;
        box.dimensions = {roundedSize.x(), roundedSize.y(), roundedSize.z()};
        Pose pose;
        pose.position = roundVector(center);
        const double roundedYaw = std::round(yaw * 1000.0) / 1000.0;
        if (roundedYaw != 0.0)
            pose.orientation =
                Eigen::Quaterniond(std::cos(0.5 * roundedYaw), 0.0, 0.0, std::sin(0.5 * roundedYaw));
        SceneObject& o = object(id);
        o.primitives.push_back(box);
        o.primitivePoses.push_back(pose);
    }

    void ScenarioSceneBuilder::addAlignedBox(const std::string& id, const Eigen::Vector3d& lower,
                                             const Eigen::Vector3d& upper)
    {
        addBox(id, 0.5 * (lower + upper), upper - lower);
    }

    void ScenarioSceneBuilder::addCylinder(const std::string& id, const Eigen::Vector3d& baseCenter,
                                           double height, double radius)
    {
        const double h = roundLength(height);
        const double r = roundLength(radius);
        if (!(h > 0.0 && r > 0.0))
            throw InputError("scenario " + scene_.name + ": object " + id,
                             "cylinder with a non-positive size");
        SolidPrimitive cylinder;
        cylinder.type = SolidPrimitive::Type::Cylinder;
        cylinder.dimensions = {h, r};
        Pose pose;
        pose.position = roundVector(baseCenter);
        // The cylinder's pose is its centre; compute it from the rounded base so both stay on the mm grid.
        pose.position.z() = roundLength(pose.position.z() + 0.5 * h);
        SceneObject& o = object(id);
        o.primitives.push_back(cylinder);
        o.primitivePoses.push_back(pose);
    }
}  // namespace ompl_mgs
