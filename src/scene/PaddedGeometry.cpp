#include "PaddedGeometry.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>

namespace ompl_mgs
{
    std::shared_ptr<fcl::CollisionGeometryd> grownPrimitive(const fcl::CollisionGeometryd& shape, double p)
    {
        switch (shape.getNodeType())
        {
            case fcl::GEOM_BOX:
            {
                const auto& box = static_cast<const fcl::Boxd&>(shape);
                return std::make_shared<fcl::Boxd>(box.side + fcl::Vector3d::Constant(2.0 * p));
            }
            case fcl::GEOM_SPHERE:
                return std::make_shared<fcl::Sphered>(static_cast<const fcl::Sphered&>(shape).radius + p);
            case fcl::GEOM_CAPSULE:
            {
                // The round caps grow with the radius; the length of the straight part stays.
                const auto& capsule = static_cast<const fcl::Capsuled&>(shape);
                return std::make_shared<fcl::Capsuled>(capsule.radius + p, capsule.lz);
            }
            case fcl::GEOM_CYLINDER:
            {
                const auto& cylinder = static_cast<const fcl::Cylinderd&>(shape);
                return std::make_shared<fcl::Cylinderd>(cylinder.radius + p, cylinder.lz + 2.0 * p);
            }
            default:
                return nullptr;
        }
    }

    std::vector<CoverSphere> paddedSpheres(const BodyCover& cover, double p)
    {
        std::vector<CoverSphere> spheres;
        spheres.reserve(cover.fine.size());
        for (const CoverSphere& s : cover.fine)
            spheres.push_back({s.center, s.radius + p, s.radius + p});
        return spheres;
    }
}  // namespace ompl_mgs
