#pragma once
// Builds the planning scene of a generated environment: named obstacles made of boxes and upright cylinders,
// all numbers rounded to a millimetre (and headings to a milliradian) so the files stay short and readable
// and the obstacles checked are exactly those written.

#include <ompl_mgs/scene/PlanningScene.h>

#include <Eigen/Core>
#include <string>

namespace ompl_mgs
{
    class ScenarioSceneBuilder
    {
      public:
        /// frameId: the planning frame every obstacle is given in.
        ScenarioSceneBuilder(std::string sceneName, std::string frameId);

        /// A box of full lengths size centred at center, turned by yaw about the z axis, added to object id
        /// (created on first use; objects keep the order of their first use).
        void addBox(const std::string& id, const Eigen::Vector3d& center, const Eigen::Vector3d& size,
                    double yaw = 0.0);
        /// A box given by its lower and upper corners (axis-aligned).
        void addAlignedBox(const std::string& id, const Eigen::Vector3d& lower, const Eigen::Vector3d& upper);
        /// An upright cylinder standing on its base centre.
        void addCylinder(const std::string& id, const Eigen::Vector3d& baseCenter, double height,
                         double radius);

        const PlanningScene& scene() const { return scene_; }

        /// v rounded to a millimetre (the resolution of every generated length).
        static double roundLength(double v);

      private:
        SceneObject& object(const std::string& id);

        PlanningScene scene_;
        std::string frameId_;
    };
}  // namespace ompl_mgs
