// MoveIt scene YAML: reading (MoveIt and MotionBenchMaker layouts), writing, round trips, and errors.

#include <ompl_mgs/InputError.h>
#include <ompl_mgs/scene/RequestYaml.h>
#include <ompl_mgs/scene/SceneYaml.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "YamlTestSupport.h"
#include "support/ScratchFolder.h"

using namespace ompl_mgs;

namespace
{
    /// The InputError message of parsing text ("" when it parses).
    std::string sceneError(const std::string& text)
    {
        return test::inputErrorOf([&text] { parsePlanningScene(text, "scene0001.yaml"); });
    }

    const char* const boxObject = R"(
world:
  collision_objects:
    - id: shelf
      header: {frame_id: base_link}
      primitives:
        - type: box
          dimensions: [1, 2, 3]
      primitive_poses:
        - position: {x: 1, y: 0, z: 0.5}
          orientation: {x: 0, y: 0, z: 0, w: 1}
)";
}  // namespace

TEST_CASE("A MoveIt scene with every shape kind reads to the expected data", "[scene][yaml]")
{
    const std::string text = R"(
name: kitchen
robot_state:
  joint_state:
    name: [joint1, joint2]
    position: [0.5, -1.25]
world:
  collision_objects:
    - id: table
      header: {frame_id: base_link}
      pose: {position: {x: 1, y: 2, z: 3}, orientation: {x: 0, y: 0, z: 0, w: 2}}
      primitives:
        - {type: box, dimensions: [1, 2, 0.1]}
        - {type: sphere, dimensions: [0.2]}
        - {type: cylinder, dimensions: [0.5, 0.1]}
        - {type: cone, dimensions: [0.3, 0.05]}
      primitive_poses:
        - {position: {x: 0, y: 0, z: 0}, orientation: {x: 0, y: 0, z: 0, w: 1}}
        - {position: {x: 0.1, y: 0, z: 0}, orientation: {x: 0, y: 0, z: 0, w: 1}}
        - {position: {x: 0.2, y: 0, z: 0}, orientation: {x: 0, y: 0, z: 1, w: 1}}
        - {position: {x: 0.3, y: 0, z: 0}, orientation: {x: 0, y: 0, z: 0, w: 1}}
    - id: bowl
      meshes:
        - resource: package://props/bowl.stl
          scale: [2, 2, 2]
        - vertices: [{x: 0, y: 0, z: 0}, {x: 1, y: 0, z: 0}, {x: 0, y: 1, z: 0}]
          triangles: [{vertex_indices: [0, 1, 2]}]
      mesh_poses:
        - {position: {x: 0, y: 0, z: 0}, orientation: {x: 0, y: 0, z: 0, w: 1}}
        - {position: {x: 0, y: 0, z: 1}, orientation: {x: 0, y: 0, z: 0, w: 1}}
)";
    const PlanningScene scene = parsePlanningScene(text, "kitchen.yaml");
    CHECK(scene.name == "kitchen");
    REQUIRE(scene.robotState.names == std::vector<std::string>{"joint1", "joint2"});
    CHECK(scene.robotState.positions == std::vector<double>{0.5, -1.25});
    CHECK(*scene.robotState.position("joint2") == -1.25);
    CHECK_FALSE(scene.robotState.position("joint3"));
    REQUIRE(scene.objects.size() == 2);

    const SceneObject& table = scene.objects[0];
    CHECK(table.id == "table");
    CHECK(table.frameId == "base_link");
    CHECK(table.pose.position == Eigen::Vector3d(1, 2, 3));
    CHECK(table.pose.orientation.w() == 1.0);  // normalised from w = 2
    REQUIRE(table.primitives.size() == 4);
    CHECK(table.primitives[0].type == SolidPrimitive::Type::Box);
    CHECK(table.primitives[1].type == SolidPrimitive::Type::Sphere);
    CHECK(table.primitives[2].type == SolidPrimitive::Type::Cylinder);
    CHECK(table.primitives[3].type == SolidPrimitive::Type::Cone);
    CHECK(table.primitives[2].dimensions == std::vector<double>{0.5, 0.1});
    CHECK(table.primitivePoses[2].orientation.z() == Approx(std::sqrt(0.5)));
    CHECK(table.primitivePoses[2].orientation.norm() == Approx(1.0).epsilon(1e-15));

    const SceneObject& bowl = scene.objects[1];
    CHECK(bowl.frameId.empty());
    REQUIRE(bowl.meshes.size() == 2);
    CHECK(bowl.meshes[0].resource == "package://props/bowl.stl");
    CHECK(bowl.meshes[0].scale == Eigen::Vector3d(2, 2, 2));
    CHECK(bowl.meshes[1].isInline());
    CHECK(bowl.meshes[1].vertices.size() == 3);
    REQUIRE(bowl.meshes[1].triangles.size() == 1);
    CHECK(bowl.meshes[1].triangles[0] == std::array<unsigned int, 3>{0, 1, 2});
    CHECK(bowl.meshPoses[1].position.z() == 1.0);
}

TEST_CASE("A MotionBenchMaker scene (lists for points, extra fields, numeric types) reads", "[scene][yaml]")
{
    // The layout of MotionBenchMaker's sceneNNNN.yaml files (written by robowflex): stamps, is_diff,
    // operation, object types, points and quaternions as lists, fixed_frame_transforms.
    const std::string text = R"(fixed_frame_transforms:
  - child_frame_id: panda_link0
    header:
      frame_id: panda_link0
      seq: 0
      stamp:
        secs: 1623361393
        nsecs: 0
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
name: (noname)+
robot_model_name: panda
robot_state:
  attached_collision_objects: []
  is_diff: false
  joint_state:
    effort: []
    header:
      frame_id: panda_link0
      seq: 0
      stamp: {secs: 0, nsecs: 0}
    name: [panda_joint1, panda_joint2]
    position: [0, -0.785]
    velocity: []
  multi_dof_joint_state:
    header: {frame_id: panda_link0}
    joint_names: []
    transforms: []
world:
  collision_objects:
    - header:
        frame_id: panda_link0
        seq: 0
        stamp: {secs: 0, nsecs: 0}
      id: Cube
      meshes: []
      mesh_poses: []
      operation: "\0"
      planes: []
      plane_poses: []
      primitive_poses:
        - orientation: [0, 0, 0.7071068, 0.7071068]
          position: [0.68, 0.05, 0.19]
      primitives:
        - dimensions: [0.36, 0.93, 0.02]
          type: 1
      subframe_names: []
      subframe_poses: []
      type: {db: "", key: ""}
  octomap:
    header: {frame_id: panda_link0}
    octomap: {binary: true, data: [], id: OcTree, resolution: 0.1}
    origin:
      orientation: [0, 0, 0, 1]
      position: [0, 0, 0]
is_diff: true
)";
    const PlanningScene scene = parsePlanningScene(text, "scene0001.yaml");
    CHECK(scene.name == "(noname)+");
    REQUIRE(scene.fixedFrames.size() == 1);
    CHECK(scene.fixedFrames[0].childFrame == "panda_link0");
    CHECK(scene.fixedFrames[0].parentFrame == "panda_link0");
    CHECK(scene.robotState.positions == std::vector<double>{0, -0.785});
    REQUIRE(scene.objects.size() == 1);
    const SceneObject& cube = scene.objects[0];
    CHECK(cube.id == "Cube");
    CHECK(cube.frameId == "panda_link0");
    REQUIRE(cube.primitives.size() == 1);
    CHECK(cube.primitives[0].type == SolidPrimitive::Type::Box);
    CHECK(cube.primitivePoses[0].position == Eigen::Vector3d(0.68, 0.05, 0.19));
    CHECK(cube.primitivePoses[0].orientation.norm() == Approx(1.0).epsilon(1e-15));
    CHECK(cube.meshes.empty());
}

TEST_CASE("Writing a scene and reading it back gives the same scene, bit for bit", "[scene][yaml]")
{
    PlanningScene scene;
    scene.name = "round: trip";  // needs quoting
    scene.robotState.names = {"a", "b", "true"};
    scene.robotState.positions = {0.1, -1e-300, 3.141592653589793};
    FixedFrame frame;
    frame.parentFrame = "world";
    frame.childFrame = "table_frame";
    frame.transform.position = Eigen::Vector3d(1.0 / 3.0, 2.0 / 7.0, -5.5);
    frame.transform.orientation = Eigen::Quaterniond(0.9, 0.1, -0.3, 0.2).normalized();
    scene.fixedFrames.push_back(frame);

    SceneObject object;
    object.id = "obstacle 1";
    object.frameId = "table_frame";
    object.pose.position = Eigen::Vector3d(0.123456789012345678, 1e10, -0.0);
    object.pose.orientation = Eigen::Quaterniond(0.5, 0.5, 0.5, 0.5);
    object.primitives = {{SolidPrimitive::Type::Box, {0.1, 0.2, 0.3}},
                         {SolidPrimitive::Type::Cone, {0.7, 1.0 / 9.0}}};
    Pose p;
    p.position = Eigen::Vector3d(0.3, 0.6, 0.9);
    p.orientation = Eigen::Quaterniond(std::cos(0.35), 0, std::sin(0.35), 0);
    object.primitivePoses = {p, Pose()};
    MeshShape file;
    file.resource = "meshes/bowl.stl";
    file.scale = Eigen::Vector3d(0.001, 0.001, 0.002);
    MeshShape inlineMesh;
    inlineMesh.vertices = {{0, 0, 0}, {1.5, 0, 0}, {0, 1.5, 0}, {0, 0, 1.0 / 3.0}};
    inlineMesh.triangles = {{0, 1, 2}, {0, 1, 3}};
    object.meshes = {file, inlineMesh};
    object.meshPoses = {Pose(), p};
    scene.objects.push_back(object);
    SceneObject empty;
    empty.id = "nothing";
    scene.objects.push_back(empty);

    const PlanningScene back = test::checkTextRoundTrip(scene, planningSceneToYaml, parsePlanningScene);
    test::checkFileRoundTrip(scene, writePlanningScene, readPlanningScene, "test_scene_roundtrip.yaml");

    // Any change is seen by the comparison (so the round-trip check above can fail).
    PlanningScene changed = back;
    changed.objects[0].primitives[1].dimensions[1] = std::nextafter(1.0 / 9.0, 1.0);
    CHECK(changed != scene);
}

TEST_CASE("Scene errors name the file, the field and the problem", "[scene][yaml][errors]")
{
    const std::string dimensions = "scene0001.yaml: world.collision_objects[0].primitives[0].dimensions";
    test::checkBrokenFields(
        boxObject,
        {{"[1, 2, 3]", "[1, 2]", dimensions + ": box needs 3 dimensions, got 2"},
         {"type: box", "type: torus",
          "scene0001.yaml: world.collision_objects[0].primitives[0].type: unknown primitive type 'torus' "
          "(expected box, sphere, cylinder or cone)"},
         {"[1, 2, 3]", "[1, .nan, 3]", dimensions + "[1]: expected a finite number, got '.nan'"},
         {"[1, 2, 3]", "[1, abc, 3]", dimensions + "[1]: expected a number, got 'abc'"},
         {"[1, 2, 3]", "[1, -2, 3]", dimensions + "[1]: dimensions must be positive"},
         {"w: 1", "w: 0",
          "scene0001.yaml: world.collision_objects[0].primitive_poses[0].orientation: quaternion has zero "
          "length"},
         {"dimensions: [1, 2, 3]", "dimensions: {a: 1}", dimensions + ": expected a list, got a map"},
         {"- id: shelf", "- name: shelf", "scene0001.yaml: world.collision_objects[0].id: missing field"}},
        sceneError);

    CHECK(sceneError(test::edited(boxObject, "[1, 2, 3]", "[1, .inf, 3]"))
              .find("dimensions[1]: expected a finite number") != std::string::npos);
    const std::string withoutPoses =
        std::string(boxObject).substr(0, std::string(boxObject).find("      primitive_poses:"));
    CHECK(sceneError(withoutPoses + "\n") ==
          "scene0001.yaml: world.collision_objects[0].primitive_poses: missing field");

    CHECK(sceneError("robot_state:\n  joint_state:\n    name: [a, b]\n    position: [1]\n") ==
          "scene0001.yaml: robot_state.joint_state: name has 2 entries but position has 1");
    CHECK(sceneError("robot_state:\n  joint_state:\n    name: [a, a]\n    position: [1, 2]\n") ==
          "scene0001.yaml: robot_state.joint_state.name[1]: joint 'a' appears twice");
    CHECK(sceneError("world: [1, 2]\n") == "scene0001.yaml: world: expected a map, got a list");
    CHECK(sceneError("") == "scene0001.yaml: empty scene file");
    CHECK(sceneError("world: {collision_objects: [{id: a, meshes: [{vertices: [[0,0,0]], triangles: "
                     "[[0, 0, 5]]}], mesh_poses: [{position: [0,0,0], orientation: [0,0,0,1]}]}]}") ==
          "scene0001.yaml: world.collision_objects[0].meshes[0].triangles[0][2]: vertex index 5 out of range "
          "(the mesh has 1 vertices)");
    CHECK(sceneError(std::string(boxObject) +
                     std::string(boxObject).substr(std::string(boxObject).find("    - id"))) ==
          "scene0001.yaml: world.collision_objects[1].id: object id 'shelf' appears twice");

    const std::string malformed = sceneError("world: {collision_objects: [\n");
    CHECK(malformed.rfind("scene0001.yaml: malformed YAML: ", 0) == 0);
    CHECK(malformed.find("line ") != std::string::npos);
}

TEST_CASE("A missing or unwritable scene file is an InputError naming it", "[scene][yaml][errors]")
{
    try
    {
        readPlanningScene("/nonexistent/scene0042.yaml");
        FAIL("no exception");
    }
    catch (const InputError& e)
    {
        CHECK(std::string(e.what()) == "/nonexistent/scene0042.yaml: cannot open file: no such scene file");
        CHECK(e.where() == "/nonexistent/scene0042.yaml");
    }
    CHECK_THROWS_AS(writePlanningScene(PlanningScene(), "/nonexistent/dir/out.yaml"), InputError);
}

TEST_CASE("A scene path that is a folder, a device or a huge file is refused before reading",
          "[scene][yaml][errors]")
{
    const std::filesystem::path dir =
        std::filesystem::path(ompl_mgs::test::scratchFolder("scene_paths"));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir / "scene0001.yaml");
    CHECK(test::inputErrorOf([&] { readPlanningScene((dir / "scene0001.yaml").string()); }) ==
          (dir / "scene0001.yaml").string() + ": is a folder, not a scene file");
    CHECK(test::inputErrorOf([] { readMotionPlanRequest("/dev/null"); }) ==
          "/dev/null: is not a regular file (a device, pipe or socket), not a request file");
    // A sparse file: 33 MiB long, nothing written.
    const std::filesystem::path huge = dir / "huge.yaml";
    std::ofstream(huge.string()).close();
    std::filesystem::resize_file(huge, std::uintmax_t(33) << 20);
    CHECK(test::inputErrorOf([&] { readPlanningScene(huge.string()); }) ==
          huge.string() + ": the scene file has 34603008 bytes, more than the 32 MiB an input file may have");
}

TEST_CASE("Aliases that expand a scene a thousand times over are refused before the scene is built",
          "[scene][yaml][errors]")
{
    // One mesh of 50000 aliased vertices, used by 2000 objects: 10^8 vertices to read from 0.4 MB of text.
    std::string bomb = "p: &p [0, 0, 1]\nt: &t [[0, 1, 2]]\nv: &v [";
    for (int k = 0; k < 50000; ++k)
        bomb += k ? ", *p" : "*p";
    bomb += "]\nworld:\n  collision_objects:\n";
    for (int k = 0; k < 2000; ++k)
        bomb += "    - {id: o" + std::to_string(k) +
                ", meshes: [{vertices: *v, triangles: *t}], mesh_poses: [{position: [0, 0, 0], orientation: "
                "[0, 0, 0, "
                "1]}]}\n";
    CHECK(sceneError(bomb) == "scene0001.yaml: YAML aliases (*name) expand to more than 100000 nodes");
    // A few aliases are fine (the box is read twice).
    CHECK(
        sceneError(
            "b: &b {type: box, dimensions: [1, 2, 3]}\nworld: {collision_objects: [{id: x, primitives: [*b, "
            "*b], primitive_poses: [{position: [0, 0, 0], orientation: [0, 0, 0, 1]}, {position: [0, 0, 1], "
            "orientation: [0, 0, 0, 1]}]}]}\n") == "");
}

TEST_CASE("The written scene text is exactly MoveIt's layout", "[scene][yaml]")
{
    // Pins the writer byte for byte (field order, flow style, number text), not only its round trip.
    PlanningScene scene;
    scene.name = "tiny";
    scene.robotState.names = {"j1"};
    scene.robotState.positions = {0.25};
    FixedFrame frame;
    frame.parentFrame = "world";
    frame.childFrame = "table";
    frame.transform.position = Eigen::Vector3d(1.0, 0.0, 0.5);
    scene.fixedFrames.push_back(frame);
    SceneObject box;
    box.id = "box";
    box.frameId = "table";
    box.primitives = {{SolidPrimitive::Type::Box, {0.1, 0.2, 0.3}}};
    box.primitivePoses = {Pose()};
    MeshShape triangle;
    triangle.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    triangle.triangles = {{0, 1, 2}};
    box.meshes = {triangle};
    box.meshPoses = {Pose()};
    scene.objects.push_back(box);

    const std::string expected = R"(name: tiny
fixed_frame_transforms:
  - header: {frame_id: world}
    child_frame_id: table
    transform:
      translation: {x: 1.0, y: 0.0, z: 0.5}
      rotation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
robot_state:
  joint_state:
    name: [j1]
    position: [0.25]
world:
  collision_objects:
    - id: box
      header: {frame_id: table}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.1, 0.2, 0.3]
      primitive_poses:
        - position: {x: 0.0, y: 0.0, z: 0.0}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        - vertices:
            - {x: 0.0, y: 0.0, z: 0.0}
            - {x: 1.0, y: 0.0, z: 0.0}
            - {x: 0.0, y: 1.0, z: 0.0}
          triangles:
            - {vertex_indices: [0, 1, 2]}
          scale: {x: 1.0, y: 1.0, z: 1.0}
      mesh_poses:
        - position: {x: 0.0, y: 0.0, z: 0.0}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
)";
    CHECK(planningSceneToYaml(scene) == expected);
    CHECK(parsePlanningScene(expected, "tiny.yaml") == scene);
}
