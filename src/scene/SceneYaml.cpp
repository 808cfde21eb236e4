#include <ompl_mgs/InputError.h>
#include <ompl_mgs/scene/SceneYaml.h>

#include <array>
#include <set>

#include "YamlField.h"
#include "YamlGeometry.h"
#include "YamlMessages.h"

namespace ompl_mgs
{
    namespace
    {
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

        std::array<unsigned int, 3> readTriangle(YamlField triangle, std::size_t vertexCount)
        {
            // MoveIt writes {vertex_indices: [a, b, c]}; a plain [a, b, c] is accepted too.
            if (triangle.isMap())
                triangle = triangle.required("vertex_indices");
            if (triangle.size() != 3)
                triangle.fail("a triangle needs 3 vertex indices, got " + std::to_string(triangle.size()));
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
            return indices;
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
                mesh.resource = readNonEmptyText(field, key, "empty mesh path");
                if (field.has("scale"))
                    mesh.scale = readScale(field.required("scale"));
                return mesh;
            }
            const YamlField vertices = field.required("vertices");
            const YamlField triangles = field.required("triangles");
            mesh.vertices = readEach(vertices, readVector3);
            if (triangles.size() == 0)
                triangles.fail("an inline mesh needs at least one triangle");
            const std::size_t vertexCount = mesh.vertices.size();
            mesh.triangles = readEach(
                triangles, [vertexCount](YamlField triangle) { return readTriangle(triangle, vertexCount); });
            if (field.has("scale"))
                mesh.scale = readScale(field.required("scale"));
            return mesh;
        }

        SceneObject readObject(const YamlField& field)
        {
            field.requireMap();
            SceneObject object;
            object.id = readNonEmptyText(field, "id", "empty object id");
            object.frameId = readFrameId(field);
            if (field.has("pose"))
                object.pose = readPose(field.required("pose"));

            object.primitives = readOptionalList(field, "primitives", readSolidPrimitive);
            if (!object.primitives.empty() || field.has("primitive_poses"))
                object.primitivePoses =
                    readPoses(field.required("primitive_poses"), object.primitives.size(), "primitives");
            object.meshes = readOptionalList(field, "meshes", readMesh);
            if (!object.meshes.empty() || field.has("mesh_poses"))
                object.meshPoses = readPoses(field.required("mesh_poses"), object.meshes.size(), "meshes");
            return object;
        }

        FixedFrame readFixedFrame(const YamlField& field)
        {
            field.requireMap();
            FixedFrame frame;
            frame.parentFrame = readFrameId(field);
            frame.childFrame = field.required("child_frame_id").text();
            const YamlField transform = field.required("transform");
            transform.requireMap();
            frame.transform.position = readVector3(transform.required("translation"));
            frame.transform.orientation = readQuaternion(transform.required("rotation"));
            return frame;
        }

        PlanningScene readScene(const YamlField& root)
        {
            requireDocumentMap(root, "scene");
            PlanningScene scene;
            if (root.has("name"))
                scene.name = root.required("name").text();
            scene.fixedFrames = readOptionalList(root, "fixed_frame_transforms", readFixedFrame);
            scene.robotState = readRobotState(root, "robot_state");
            if (root.has("world"))
            {
                std::set<std::string> ids;
                scene.objects = readOptionalList(
                    root.required("world"), "collision_objects",
                    [&ids](const YamlField& entry)
                    {
                        SceneObject object = readObject(entry);
                        if (!ids.insert(object.id).second)
                            entry.required("id").fail("object id '" + object.id + "' appears twice");
                        return object;
                    });
            }
            return scene;
        }

        void emitTriangle(YAML::Emitter& out, const std::array<unsigned int, 3>& t)
        {
            out << YAML::Flow << YAML::BeginMap;
            emitKey(out, "vertex_indices");
            out << YAML::Flow << YAML::BeginSeq << t[0] << t[1] << t[2] << YAML::EndSeq << YAML::EndMap;
        }

        void emitMesh(YAML::Emitter& out, const MeshShape& mesh)
        {
            out << YAML::BeginMap;
            if (!mesh.isInline())
            {
                emitTextField(out, "resource", mesh.resource);
            }
            else
            {
                emitList(out, "vertices", mesh.vertices, emitVector3);
                emitList(out, "triangles", mesh.triangles, emitTriangle);
            }
            emitKey(out, "scale");
            emitVector3(out, mesh.scale);
            out << YAML::EndMap;
        }

        void emitObject(YAML::Emitter& out, const SceneObject& object)
        {
            out << YAML::BeginMap;
            emitTextField(out, "id", object.id);
            emitKey(out, "header");
            emitHeader(out, object.frameId);
            emitKey(out, "pose");
            emitPose(out, object.pose);
            emitList(out, "primitives", object.primitives, emitSolidPrimitive);
            emitList(out, "primitive_poses", object.primitivePoses, emitPose);
            emitList(out, "meshes", object.meshes, emitMesh);
            emitList(out, "mesh_poses", object.meshPoses, emitPose);
            out << YAML::EndMap;
        }

        void emitFixedFrame(YAML::Emitter& out, const FixedFrame& frame)
        {
            out << YAML::BeginMap;
            emitKey(out, "header");
            emitHeader(out, frame.parentFrame);
            emitTextField(out, "child_frame_id", frame.childFrame);
            emitKey(out, "transform");
            out << YAML::BeginMap;
            emitKey(out, "translation");
            emitVector3(out, frame.transform.position);
            emitKey(out, "rotation");
            emitQuaternion(out, frame.transform.orientation);
            out << YAML::EndMap;
            out << YAML::EndMap;
        }
    }  // namespace

    PlanningScene readPlanningScene(const std::string& path)
    {
        return readScene(YamlField::loadFile(path, "scene file"));
    }

    PlanningScene parsePlanningScene(const std::string& text, const std::string& source)
    {
        return readScene(YamlField::parseText(text, source));
    }

    std::string planningSceneToYaml(const PlanningScene& scene)
    {
        YAML::Emitter out;
        out << YAML::BeginMap;
        emitTextField(out, "name", scene.name);
        emitList(out, "fixed_frame_transforms", scene.fixedFrames, emitFixedFrame);
        emitRobotState(out, "robot_state", scene.robotState);
        emitKey(out, "world");
        out << YAML::BeginMap;
        emitList(out, "collision_objects", scene.objects, emitObject);
        out << YAML::EndMap;
        emitKey(out, "is_diff");
        out << false;
        out << YAML::EndMap;
        return documentText(out);
    }

    void writePlanningScene(const PlanningScene& scene, const std::string& path)
    {
        writeTextFile(path, planningSceneToYaml(scene));
    }
}  // namespace ompl_mgs
