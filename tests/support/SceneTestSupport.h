#pragma once
// Scene test helpers (header only: the scene module is linked by the tests that include it): box objects at
// a pose, a cube STL file, and group states of a problem context.

#include <ompl_mgs/scene/ProblemContext.h>

#include <Eigen/Geometry>
#include <fstream>
#include <string>
#include <vector>

namespace ompl_mgs
{
    namespace test
    {
        inline Pose poseOf(const Eigen::Isometry3d& transform)
        {
            Pose pose;
            pose.position = transform.translation();
            pose.orientation = Eigen::Quaterniond(transform.linear());
            return pose;
        }

        /// A scene object made of one box primitive of the given size at pose.
        inline SceneObject boxObject(const std::string& id, const Eigen::Vector3d& size,
                                     const Eigen::Isometry3d& pose)
        {
            SceneObject object;
            object.id = id;
            object.primitives.push_back({SolidPrimitive::Type::Box, {size.x(), size.y(), size.z()}});
            object.primitivePoses.push_back(poseOf(pose));
            return object;
        }

        /// Writes an ASCII STL of the cube [-halfSize, halfSize]^3 (12 triangles) to path.
        inline void writeCubeStl(const std::string& path, double halfSize)
        {
            std::ofstream stl(path);
            stl << "solid cube\n";
            const int faces[12][3][3] = {
                {{-1, -1, -1}, {1, 1, -1}, {1, -1, -1}}, {{-1, -1, -1}, {-1, 1, -1}, {1, 1, -1}},
                {{-1, -1, 1}, {1, -1, 1}, {1, 1, 1}},    {{-1, -1, 1}, {1, 1, 1}, {-1, 1, 1}},
                {{-1, -1, -1}, {1, -1, -1}, {1, -1, 1}}, {{-1, -1, -1}, {1, -1, 1}, {-1, -1, 1}},
                {{-1, 1, -1}, {1, 1, 1}, {1, 1, -1}},    {{-1, 1, -1}, {-1, 1, 1}, {1, 1, 1}},
                {{-1, -1, -1}, {-1, 1, 1}, {-1, 1, -1}}, {{-1, -1, -1}, {-1, -1, 1}, {-1, 1, 1}},
                {{1, -1, -1}, {1, 1, -1}, {1, 1, 1}},    {{1, -1, -1}, {1, 1, 1}, {1, -1, 1}}};
            for (const auto& face : faces)
            {
                stl << "facet normal 0 0 0\nouter loop\n";
                for (const auto& v : face)
                    stl << "vertex " << halfSize * v[0] << " " << halfSize * v[1] << " " << halfSize * v[2]
                        << "\n";
                stl << "endloop\nendfacet\n";
            }
            stl << "endsolid cube\n";
        }

        /// A state of the context's group with the given values (group variable order).
        inline ompl::base::ScopedState<> groupState(const ProblemContext& ctx,
                                                    const std::vector<double>& values)
        {
            ompl::base::ScopedState<> state(ctx.space);
            for (std::size_t i = 0; i < values.size(); ++i)
                state[i] = values[i];
            return state;
        }
    }  // namespace test
}  // namespace ompl_mgs
