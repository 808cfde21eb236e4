#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/robot/MeshLoader.h>

#include <assimp/Importer.hpp>
#include <filesystem>
#include <vector>

namespace ompl_mgs
{
    namespace
    {
        void collectTriangles(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parentTransform,
                              const Eigen::Vector3d& scale, std::vector<fcl::Vector3d>& points,
                              std::vector<fcl::Triangle>& triangles)
        {
            const aiMatrix4x4 transform = parentTransform * node->mTransformation;
            for (unsigned int m = 0; m < node->mNumMeshes; ++m)
            {
                const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
                const std::size_t first = points.size();
                for (unsigned int v = 0; v < mesh->mNumVertices; ++v)
                {
                    const aiVector3D p = transform * mesh->mVertices[v];
                    points.emplace_back(p.x * scale.x(), p.y * scale.y(), p.z * scale.z());
                }
                for (unsigned int f = 0; f < mesh->mNumFaces; ++f)
                {
                    const aiFace& face = mesh->mFaces[f];
                    if (face.mNumIndices == 3)  // points and lines left by the triangulation carry no volume
                        triangles.emplace_back(first + face.mIndices[0], first + face.mIndices[1],
                                               first + face.mIndices[2]);
                }
            }
            for (unsigned int c = 0; c < node->mNumChildren; ++c)
                collectTriangles(scene, node->mChildren[c], transform, scale, points, triangles);
        }
    }  // namespace

    std::shared_ptr<fcl::CollisionGeometryd> loadMesh(const std::string& path, const Eigen::Vector3d& scale,
                                                      const std::string& where)
    {
        std::error_code ec;
        if (!std::filesystem::is_regular_file(path, ec))
            throw InputError(where, "mesh file not found: " + path);
        if (!scale.allFinite() || (scale.array() == 0.0).any())
            throw InputError(where, "mesh '" + path + "': scale must be finite and non-zero");

        Assimp::Importer importer;
        // RViz and MoveIt show Collada files in their own axes; assimp would otherwise rotate Z-up files to
        // Y-up.
        importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
        const aiScene* scene = importer.ReadFile(
            path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
        if (scene == nullptr || scene->mRootNode == nullptr)
            throw InputError(where, "cannot read mesh '" + path + "': " + importer.GetErrorString());

        std::vector<fcl::Vector3d> points;
        std::vector<fcl::Triangle> triangles;
        collectTriangles(scene, scene->mRootNode, aiMatrix4x4(), scale, points, triangles);
        if (triangles.empty())
            throw InputError(where, "mesh '" + path + "' has no triangles");
        for (const fcl::Vector3d& p : points)
            if (!p.allFinite())
                throw InputError(where, "mesh '" + path + "' has a non-finite vertex");

        return makeMeshModel(points, triangles);
    }

    std::shared_ptr<fcl::CollisionGeometryd> makeMeshModel(const std::vector<fcl::Vector3d>& points,
                                                           const std::vector<fcl::Triangle>& triangles)
    {
        auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
        model->beginModel(static_cast<int>(triangles.size()), static_cast<int>(points.size()));
        model->addSubModel(points, triangles);
        model->endModel();
        model->computeLocalAABB();
        return model;
    }
}  // namespace ompl_mgs
