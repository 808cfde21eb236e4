#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cone.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/robot/MeshLoader.h>
#include <ompl_mgs/scene/CollisionWorld.h>

#include <cstdint>
#include <sstream>

namespace ompl_mgs
{
    namespace
    {
        std::string folderOf(const std::string& file)
        {
            const std::size_t slash = file.find_last_of('/');
            return slash == std::string::npos ? std::string(".") : file.substr(0, slash == 0 ? 1 : slash);
        }

        std::string describePrimitive(const SolidPrimitive& primitive)
        {
            std::ostringstream text;
            text << SolidPrimitive::typeName(primitive.type);
            for (std::size_t i = 0; i < primitive.dimensions.size(); ++i)
                text << (i == 0 ? " " : " x ") << primitive.dimensions[i];
            return text.str();
        }

        // Resolves a frame of the scene to the planning frame; fixed frames may chain (bounded, so that a
        // cycle in the file is an error and not a hang).
        std::optional<Eigen::Isometry3d> resolveFrame(const std::string& frame, const PlanningScene& scene,
                                                      const CollisionWorld::FrameLookup& frames, int depth)
        {
            if (frame.empty())
                return Eigen::Isometry3d::Identity();
            if (depth > 32)
                return std::nullopt;
            for (const FixedFrame& fixed : scene.fixedFrames)
                if (fixed.childFrame == frame && fixed.parentFrame != frame)
                {
                    const auto parent = resolveFrame(fixed.parentFrame, scene, frames, depth + 1);
                    if (parent)
                        return *parent * fixed.transform.toIsometry();
                }
            if (frames)
                return frames(frame);
            return std::nullopt;
        }
    }  // namespace

    CollisionWorld::CollisionWorld()
    {
        manager_.setup();
    }

    CollisionWorld::CollisionWorld(std::vector<Body> bodies) : bodies_(std::move(bodies))
    {
        objects_.reserve(bodies_.size());
        std::vector<fcl::CollisionObjectd*> raw;
        raw.reserve(bodies_.size());
        for (std::size_t i = 0; i < bodies_.size(); ++i)
        {
            auto object = std::make_unique<fcl::CollisionObjectd>(bodies_[i].geometry, bodies_[i].pose);
            object->computeAABB();
            // The index, not a pointer to the body, so that moving the vector cannot break it.
            object->setUserData(reinterpret_cast<void*>(static_cast<std::intptr_t>(i)));
            raw.push_back(object.get());
            objects_.push_back(std::move(object));
        }
        manager_.registerObjects(raw);
        manager_.setup();
    }

    CollisionWorld::~CollisionWorld() = default;

    int CollisionWorld::bodyIndex(const fcl::CollisionObjectd* object) const
    {
        const auto index = reinterpret_cast<std::intptr_t>(object->getUserData());
        if (index < 0 || static_cast<std::size_t>(index) >= objects_.size() ||
            objects_[index].get() != object)
            return -1;
        return static_cast<int>(index);
    }

    std::shared_ptr<fcl::CollisionGeometryd> CollisionWorld::makePrimitive(const SolidPrimitive& primitive)
    {
        const std::vector<double>& d = primitive.dimensions;
        switch (primitive.type)
        {
            case SolidPrimitive::Type::Box:
                return std::make_shared<fcl::Boxd>(d.at(0), d.at(1), d.at(2));
            case SolidPrimitive::Type::Sphere:
                return std::make_shared<fcl::Sphered>(d.at(0));
            case SolidPrimitive::Type::Cylinder:
                return std::make_shared<fcl::Cylinderd>(d.at(1), d.at(0));
            case SolidPrimitive::Type::Cone:
                return std::make_shared<fcl::Coned>(d.at(1), d.at(0));
        }
        throw std::logic_error("CollisionWorld::makePrimitive: unknown primitive type");
    }

    std::shared_ptr<fcl::CollisionGeometryd> CollisionWorld::makeInlineMesh(const MeshShape& mesh,
                                                                            const std::string& where)
    {
        if (mesh.vertices.empty() || mesh.triangles.empty())
            throw InputError(where, "inline mesh has no triangles");
        std::vector<fcl::Vector3d> points;
        points.reserve(mesh.vertices.size());
        for (const Eigen::Vector3d& v : mesh.vertices)
            points.push_back(v.cwiseProduct(mesh.scale));
        std::vector<fcl::Triangle> triangles;
        triangles.reserve(mesh.triangles.size());
        for (const auto& t : mesh.triangles)
        {
            if (t[0] >= points.size() || t[1] >= points.size() || t[2] >= points.size())
                throw InputError(where, "triangle refers to a vertex that does not exist");
            triangles.emplace_back(t[0], t[1], t[2]);
        }
        return makeMeshModel(points, triangles);
    }

    std::shared_ptr<const CollisionWorld> CollisionWorld::fromScene(const PlanningScene& scene,
                                                                    const std::string& sceneFile,
                                                                    const FrameLookup& frames,
                                                                    const PackageResolver& packages)
    {
        const std::string folder = folderOf(sceneFile);
        std::vector<Body> bodies;
        for (std::size_t i = 0; i < scene.objects.size(); ++i)
        {
            const SceneObject& object = scene.objects[i];
            const std::string field = sceneFile + ": world.collision_objects[" + std::to_string(i) + "]";
            const auto frame = resolveFrame(object.frameId, scene, frames, 0);
            if (!frame)
                throw InputError(field + ".header.frame_id", "unknown frame '" + object.frameId +
                                                                 "' (not a robot link nor a fixed frame)");
            const Eigen::Isometry3d objectPose = *frame * object.pose.toIsometry();
            for (std::size_t k = 0; k < object.primitives.size(); ++k)
            {
                Body body;
                body.objectId = object.id;
                body.description = describePrimitive(object.primitives[k]);
                body.geometry = makePrimitive(object.primitives[k]);
                body.pose = objectPose * object.primitivePoses.at(k).toIsometry();
                bodies.push_back(std::move(body));
            }
            for (std::size_t k = 0; k < object.meshes.size(); ++k)
            {
                const MeshShape& mesh = object.meshes[k];
                const std::string where = field + ".meshes[" + std::to_string(k) + "]";
                Body body;
                body.objectId = object.id;
                if (mesh.isInline())
                {
                    body.description =
                        "inline mesh of " + std::to_string(mesh.triangles.size()) + " triangles";
                    body.geometry = makeInlineMesh(mesh, where);
                }
                else
                {
                    body.description = "mesh " + mesh.resource;
                    const std::string path = packages.resolve(mesh.resource, folder, where);
                    body.geometry = loadMesh(path, mesh.scale, where);
                }
                body.pose = objectPose * object.meshPoses.at(k).toIsometry();
                bodies.push_back(std::move(body));
            }
        }
        return std::make_shared<const CollisionWorld>(std::move(bodies));
    }
}  // namespace ompl_mgs
