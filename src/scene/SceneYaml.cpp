#include <ompl_mgs/InputError.h>
#include <ompl_mgs/scene/SceneYaml.h>

#include <fstream>
#include <set>

#include "YamlField.h"
#include "YamlGeometry.h"

namespace ompl_mgs
{
    namespace
    {
        std::string frameOf(const YamlField& stamped)
        {
            if (!stamped.has("header"))
                return "";
            const YamlField header = stamped.required("header");
            return header.has("frame_id") ? header.required("frame_id").text() : "";
        }

        Eigen::Vector3d readScale(const YamlField& field)
        {
            // A single number scales uniformly (URDF-like files); otherwise three factors.
            Eigen::Vector3d scale =
                field.isScalar() ? Eigen::Vector3d::Constant(field.number()) : readVector3(field);
            for (int i = 0; i < 3; ++i)
                if (!(scale[i] > 0.0))
                    field.fail("scale factors must be positive");
            return scale;
        }

        MeshShape readMesh(const YamlField& field)
        {
            field.requireMap();
            MeshShape mesh;
            const bool hasFile = field.has("resource") || field.has("file") || field.has("filename");
            const bool hasInline = field.has("vertices") || field.has("triangles");
            if (hasFile && hasInline)
                field.fail("a mesh has either a file (resource) or inline vertices and triangles, not both");
            if (!hasFile && !hasInline)
                field.fail("a mesh needs a file (resource) or inline vertices and triangles");
            if (hasFile)
            {
                const char* key = field.has("resource") ? "resource"
                                  : field.has("file")   ? "file"
                                                        : "filename";
                const YamlField resource = field.required(key);
                mesh.resource = resource.text();
                if (mesh.resource.empty())
                    resource.fail("empty mesh path");
                if (field.has("scale"))
                    mesh.scale = readScale(field.required("scale"));
                return mesh;
            }
            const YamlField vertices = field.required("vertices");
            const YamlField triangles = field.required("triangles");
            const std::size_t vertexCount = vertices.size();
            mesh.vertices.reserve(vertexCount);
            for (std::size_t i = 0; i < vertexCount; ++i)
                mesh.vertices.push_back(readVector3(vertices.element(i)));
            const std::size_t triangleCount = triangles.size();
            if (triangleCount == 0)
                triangles.fail("an inline mesh needs at least one triangle");
            mesh.triangles.reserve(triangleCount);
            for (std::size_t i = 0; i < triangleCount; ++i)
            {
                // MoveIt writes {vertex_indices: [a, b, c]}; a plain [a, b, c] is accepted too.
                YamlField triangle = triangles.element(i);
                if (triangle.isMap())
                    triangle = triangle.required("vertex_indices");
                if (triangle.size() != 3)
                    triangle.fail("a triangle needs 3 vertex indices, got " +
                                  std::to_string(triangle.size()));
                std::array<unsigned int, 3> indices{};
                for (std::size_t k = 0; k < 3; ++k)
                {
                    const YamlField index = triangle.element(k);
                    const long long value = index.integer();
                    if (value < 0 || static_cast<std::size_t>(value) >= vertexCount)
                        index.fail("vertex index " + std::to_string(value) + " out of range (the mesh has " +
                                   std::to_string(vertexCount) + " vertices)");
                    indices[k] = static_cast<unsigned int>(value);
                }
                mesh.triangles.push_back(indices);
            }
            if (field.has("scale"))
                mesh.scale = readScale(field.required("scale"));
            return mesh;
        }

        SceneObject readObject(const YamlField& field)
        {
            field.requireMap();
            SceneObject object;
            const YamlField id = field.required("id");
            object.id = id.text();
            if (object.id.empty())
                id.fail("empty object id");
            object.frameId = frameOf(field);
            if (field.has("pose"))
                object.pose = readPose(field.required("pose"));

            if (field.has("primitives"))
            {
                const YamlField primitives = field.required("primitives");
                for (std::size_t i = 0; i < primitives.size(); ++i)
                    object.primitives.push_back(readSolidPrimitive(primitives.element(i)));
            }
            if (!object.primitives.empty() || field.has("primitive_poses"))
                object.primitivePoses =
                    readPoses(field.required("primitive_poses"), object.primitives.size(), "primitives");
            if (field.has("meshes"))
            {
                const YamlField meshes = field.required("meshes");
                for (std::size_t i = 0; i < meshes.size(); ++i)
                    object.meshes.push_back(readMesh(meshes.element(i)));
            }
            if (!object.meshes.empty() || field.has("mesh_poses"))
                object.meshPoses = readPoses(field.required("mesh_poses"), object.meshes.size(), "meshes");
            return object;
        }

        FixedFrame readFixedFrame(const YamlField& field)
        {
            field.requireMap();
            FixedFrame frame;
            frame.parentFrame = frameOf(field);
            frame.childFrame = field.required("child_frame_id").text();
            const YamlField transform = field.required("transform");
            transform.requireMap();
            frame.transform.position = readVector3(transform.required("translation"));
            frame.transform.orientation = readQuaternion(transform.required("rotation"));
            return frame;
        }

        PlanningScene readScene(const YamlField& root)
        {
            if (root.isNull())
                root.fail("empty scene file");
            root.requireMap();
            PlanningScene scene;
            if (root.has("name"))
                scene.name = root.required("name").text();
            if (root.has("fixed_frame_transforms"))
            {
                const YamlField frames = root.required("fixed_frame_transforms");
                for (std::size_t i = 0; i < frames.size(); ++i)
                    scene.fixedFrames.push_back(readFixedFrame(frames.element(i)));
            }
            if (root.has("robot_state"))
            {
                const YamlField robotState = root.required("robot_state");
                if (robotState.has("joint_state"))
                    scene.robotState = readJointState(robotState.required("joint_state"));
            }
            if (root.has("world"))
            {
                const YamlField world = root.required("world");
                if (world.has("collision_objects"))
                {
                    const YamlField objects = world.required("collision_objects");
                    std::set<std::string> ids;
                    for (std::size_t i = 0; i < objects.size(); ++i)
                    {
                        scene.objects.push_back(readObject(objects.element(i)));
                        if (!ids.insert(scene.objects.back().id).second)
                            objects.element(i).required("id").fail("object id '" + scene.objects.back().id +
                                                                   "' appears twice");
                    }
                }
            }
            return scene;
        }

        void emitMesh(YAML::Emitter& out, const MeshShape& mesh)
        {
            out << YAML::BeginMap;
            if (!mesh.isInline())
            {
                out << YAML::Key << "resource" << YAML::Value << mesh.resource;
            }
            else
            {
                out << YAML::Key << "vertices" << YAML::Value << YAML::BeginSeq;
                for (const Eigen::Vector3d& v : mesh.vertices)
                    emitVector3(out, v);
                out << YAML::EndSeq;
                out << YAML::Key << "triangles" << YAML::Value << YAML::BeginSeq;
                for (const auto& t : mesh.triangles)
                    out << YAML::Flow << YAML::BeginMap << YAML::Key << "vertex_indices" << YAML::Value
                        << YAML::Flow << YAML::BeginSeq << t[0] << t[1] << t[2] << YAML::EndSeq
                        << YAML::EndMap;
                out << YAML::EndSeq;
            }
            out << YAML::Key << "scale" << YAML::Value;
            emitVector3(out, mesh.scale);
            out << YAML::EndMap;
        }

        void emitObject(YAML::Emitter& out, const SceneObject& object)
        {
            out << YAML::BeginMap;
            out << YAML::Key << "id" << YAML::Value << object.id;
            out << YAML::Key << "header" << YAML::Value;
            emitHeader(out, object.frameId);
            out << YAML::Key << "pose" << YAML::Value;
            emitPose(out, object.pose);
            out << YAML::Key << "primitives" << YAML::Value << YAML::BeginSeq;
            for (const SolidPrimitive& p : object.primitives)
                emitSolidPrimitive(out, p);
            out << YAML::EndSeq;
            out << YAML::Key << "primitive_poses" << YAML::Value << YAML::BeginSeq;
            for (const Pose& p : object.primitivePoses)
                emitPose(out, p);
            out << YAML::EndSeq;
            out << YAML::Key << "meshes" << YAML::Value << YAML::BeginSeq;
            for (const MeshShape& m : object.meshes)
                emitMesh(out, m);
            out << YAML::EndSeq;
            out << YAML::Key << "mesh_poses" << YAML::Value << YAML::BeginSeq;
            for (const Pose& p : object.meshPoses)
                emitPose(out, p);
            out << YAML::EndSeq;
            out << YAML::EndMap;
        }
    }  // namespace

    PlanningScene readPlanningScene(const std::string& path)
    {
        return readScene(YamlField::loadFile(path));
    }

    PlanningScene parsePlanningScene(const std::string& text, const std::string& source)
    {
        return readScene(YamlField::parseText(text, source));
    }

    std::string planningSceneToYaml(const PlanningScene& scene)
    {
        YAML::Emitter out;
        out << YAML::BeginMap;
        out << YAML::Key << "name" << YAML::Value << scene.name;
        out << YAML::Key << "fixed_frame_transforms" << YAML::Value << YAML::BeginSeq;
        for (const FixedFrame& frame : scene.fixedFrames)
        {
            out << YAML::BeginMap;
            out << YAML::Key << "header" << YAML::Value;
            emitHeader(out, frame.parentFrame);
            out << YAML::Key << "child_frame_id" << YAML::Value << frame.childFrame;
            out << YAML::Key << "transform" << YAML::Value << YAML::BeginMap;
            out << YAML::Key << "translation" << YAML::Value;
            emitVector3(out, frame.transform.position);
            out << YAML::Key << "rotation" << YAML::Value;
            emitQuaternion(out, frame.transform.orientation);
            out << YAML::EndMap;
            out << YAML::EndMap;
        }
        out << YAML::EndSeq;
        out << YAML::Key << "robot_state" << YAML::Value << YAML::BeginMap;
        out << YAML::Key << "joint_state" << YAML::Value;
        emitJointState(out, scene.robotState);
        out << YAML::EndMap;
        out << YAML::Key << "world" << YAML::Value << YAML::BeginMap;
        out << YAML::Key << "collision_objects" << YAML::Value << YAML::BeginSeq;
        for (const SceneObject& object : scene.objects)
            emitObject(out, object);
        out << YAML::EndSeq;
        out << YAML::EndMap;
        out << YAML::Key << "is_diff" << YAML::Value << false;
        out << YAML::EndMap;
        return std::string(out.c_str()) + "\n";
    }

    void writePlanningScene(const PlanningScene& scene, const std::string& path)
    {
        const std::string text = planningSceneToYaml(scene);
        std::ofstream file(path, std::ios::binary);
        if (!file || !(file << text) || !file.flush())
            throw InputError(path, "cannot write file");
    }
}  // namespace ompl_mgs
