// Collision geometry: primitives (capsules too), several shapes per link, meshes through assimp.

#include <catch2/catch.hpp>
#include <cstdint>
#include <cstring>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>

#include <ompl_mgs/InputError.h>
#include <ompl_mgs/robot/MeshLoader.h>
#include <ompl_mgs/robot/RobotModel.h>

#include "robot/RobotTestFiles.h"

using namespace ompl_mgs;
using namespace ompl_mgs_test;

namespace
{
    /// A binary STL of an axis-aligned box [0, sx] x [0, sy] x [0, sz] (12 triangles).
    std::string boxStl(double sx, double sy, double sz)
    {
        const float c[8][3] = {{0, 0, 0},
                               {float(sx), 0, 0},
                               {0, float(sy), 0},
                               {float(sx), float(sy), 0},
                               {0, 0, float(sz)},
                               {float(sx), 0, float(sz)},
                               {0, float(sy), float(sz)},
                               {float(sx), float(sy), float(sz)}};
        const int faces[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                  {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
        std::string out(80, ' ');
        const std::uint32_t count = 12;
        out.append(reinterpret_cast<const char*>(&count), 4);
        for (const auto& f : faces)
        {
            const float normal[3] = {0, 0, 0};
            out.append(reinterpret_cast<const char*>(normal), 12);
            for (int k = 0; k < 3; ++k)
                out.append(reinterpret_cast<const char*>(c[f[k]]), 12);
            out.append(2, '\0');
        }
        return out;
    }

    const fcl::BVHModel<fcl::OBBRSSd>& asMesh(const std::shared_ptr<fcl::CollisionGeometryd>& g)
    {
        const auto* mesh = dynamic_cast<const fcl::BVHModel<fcl::OBBRSSd>*>(g.get());
        REQUIRE(mesh != nullptr);
        return *mesh;
    }
}  // namespace

TEST_CASE("Primitive collision shapes, capsules and several shapes per link", "[robot][geometry]")
{
    const std::string text = urdf(R"(
  <link name="a">
    <collision><origin xyz="1 2 3" rpy="0 0 1.5707963267948966"/><geometry><box size="0.1 0.2 0.3"/></geometry></collision>
    <collision><geometry><cylinder radius="0.05" length="0.4"/></geometry></collision>
    <collision><geometry><sphere radius="0.25"/></geometry></collision>
    <collision><origin xyz="0 0 0.5"/><geometry><capsule radius="0.06" length="0.3"/></geometry></collision>
    <visual><geometry><mesh filename="does/not/matter.dae"/></geometry></visual>
  </link>
  <link name="b"/>
  <joint name="j" type="fixed"><parent link="a"/><child link="b"/></joint>)");
    const auto model = RobotModel::fromStrings(text, "", PackageResolver(), ".");
    const auto& shapes = model->collisionGeometry(model->linkIndex("a"));
    REQUIRE(shapes.size() == 4);
    CHECK(model->collisionGeometry(model->linkIndex("b")).empty());

    const auto* box = dynamic_cast<const fcl::Boxd*>(shapes[0].geometry.get());
    REQUIRE(box != nullptr);
    CHECK(box->side.isApprox(Eigen::Vector3d(0.1, 0.2, 0.3)));
    CHECK(shapes[0].origin.translation().isApprox(Eigen::Vector3d(1, 2, 3)));
    CHECK((shapes[0].origin.linear() * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm() < 1e-12);
    CHECK(shapes[0].description == "box 0.1x0.2x0.3");

    const auto* cylinder = dynamic_cast<const fcl::Cylinderd*>(shapes[1].geometry.get());
    REQUIRE(cylinder != nullptr);
    CHECK(cylinder->radius == 0.05);
    CHECK(cylinder->lz == 0.4);
    const auto* sphere = dynamic_cast<const fcl::Sphered*>(shapes[2].geometry.get());
    REQUIRE(sphere != nullptr);
    CHECK(sphere->radius == 0.25);
    const auto* capsule = dynamic_cast<const fcl::Capsuled*>(shapes[3].geometry.get());
    REQUIRE(capsule != nullptr);
    CHECK(capsule->radius == 0.06);
    CHECK(capsule->lz == 0.3);
    CHECK(shapes[3].origin.translation().isApprox(Eigen::Vector3d(0, 0, 0.5)));
    CHECK(shapes[3].description == "capsule r=0.06 l=0.3");
}

TEST_CASE("STL mesh loaded from a file the test writes", "[robot][geometry][mesh]")
{
    const std::string dir = scratchDir("mesh_stl");
    const std::string path = writeFile(dir, "box.stl", boxStl(0.1, 0.2, 0.4));
    const auto geometry = loadMesh(path, Eigen::Vector3d(1, 1, 1), "test");
    const auto& mesh = asMesh(geometry);
    CHECK(mesh.num_tris == 12);
    CHECK(mesh.num_vertices == 8);  // identical vertices joined
    geometry->computeLocalAABB();
    CHECK(geometry->aabb_local.min_.isApprox(Eigen::Vector3d(0, 0, 0), 1e-6));
    CHECK((geometry->aabb_local.max_ - Eigen::Vector3d(0.1, 0.2, 0.4)).norm() < 1e-6);

    const auto scaled = loadMesh(path, Eigen::Vector3d(2, 1, 0.5), "test");
    scaled->computeLocalAABB();
    CHECK((scaled->aabb_local.max_ - Eigen::Vector3d(0.2, 0.2, 0.2)).norm() < 1e-6);
}

TEST_CASE("OBJ mesh through a URDF with package:// and scale", "[robot][geometry][mesh]")
{
    const std::string dir = scratchDir("mesh_obj");
    writeFile(dir, "pkg/meshes/tet.obj",
              "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
    const std::string path = writeFile(dir, "robot.urdf", urdf(R"(
  <link name="a"><collision><geometry><mesh filename="package://pkg/meshes/tet.obj" scale="0.5 0.5 2"/></geometry>
  </collision></link>)"));
    PackageResolver packages;
    packages.useRosPackagePath(false);
    packages.addPackage("pkg", dir + "/pkg");
    const auto model = RobotModel::load(path, "", packages);
    const auto& shapes = model->collisionGeometry(0);
    REQUIRE(shapes.size() == 1);
    CHECK(asMesh(shapes[0].geometry).num_tris == 4);
    shapes[0].geometry->computeLocalAABB();
    CHECK((shapes[0].geometry->aabb_local.max_ - Eigen::Vector3d(0.5, 0.5, 2)).norm() < 1e-6);
    CHECK(shapes[0].description == "mesh package://pkg/meshes/tet.obj");
}

TEST_CASE("Collada mesh: unit and up axis as RViz shows them", "[robot][geometry][mesh]")
{
    const std::string dir = scratchDir("mesh_dae");
    // One triangle, in centimetres, in a Z_UP file: assimp must scale it and must not rotate it.
    const std::string dae = R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="centimeter" meter="0.01"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries><geometry id="g"><mesh>
    <source id="p"><float_array id="pa" count="9">0 0 0 100 0 0 0 0 100</float_array>
      <technique_common><accessor source="#pa" count="3" stride="3"><param name="X" type="float"/>
      <param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
    <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
    <triangles count="1"><input semantic="VERTEX" source="#v" offset="0"/><p>0 1 2</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="s"><node id="n"><instance_geometry url="#g"/></node></visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
)";
    const std::string path = writeFile(dir, "tri.dae", dae);
    const auto geometry = loadMesh(path, Eigen::Vector3d(1, 1, 1), "test");
    CHECK(asMesh(geometry).num_tris == 1);
    geometry->computeLocalAABB();
    CHECK((geometry->aabb_local.max_ - Eigen::Vector3d(1, 0, 1)).norm() < 1e-6);
}

TEST_CASE("Mesh errors name the URDF, the link and the path", "[robot][geometry][mesh][errors]")
{
    const std::string dir = scratchDir("mesh_errors");
    writeFile(dir, "garbage.stl", "this is not a mesh");
    const std::string missing = writeFile(dir, "missing.urdf", urdf(R"(
  <link name="hand"><collision><geometry><mesh filename="meshes/nothere.stl"/></geometry></collision></link>)"));
    try
    {
        RobotModel::load(missing, "");
        FAIL("no exception");
    }
    catch (const InputError& e)
    {
        const std::string message = e.what();
        CHECK(message.find(missing) != std::string::npos);
        CHECK(message.find("link 'hand'") != std::string::npos);
        CHECK(message.find("nothere.stl") != std::string::npos);
    }
    const std::string unreadable = writeFile(dir, "unreadable.urdf", urdf(R"(
  <link name="hand"><collision><geometry><mesh filename="garbage.stl"/></geometry></collision></link>)"));
    try
    {
        RobotModel::load(unreadable, "");
        FAIL("no exception");
    }
    catch (const InputError& e)
    {
        const std::string message = e.what();
        CHECK(message.find(unreadable) != std::string::npos);
        CHECK(message.find("link 'hand'") != std::string::npos);
        CHECK(message.find("garbage.stl") != std::string::npos);
    }
    const std::string badShape = writeFile(dir, "badshape.urdf", urdf(R"(
  <link name="a"><collision><geometry><cone radius="1" length="1"/></geometry></collision></link>)"));
    CHECK_THROWS_WITH(RobotModel::load(badShape, ""), Catch::Contains("unknown geometry type 'cone'"));
    const std::string negative = writeFile(dir, "negative.urdf", urdf(R"(
  <link name="a"><collision><geometry><capsule radius="-1" length="1"/></geometry></collision></link>)"));
    CHECK_THROWS_WITH(RobotModel::load(negative, ""),
                      Catch::Contains("link 'a' collision 0 <capsule> radius"));
    CHECK_THROWS_AS(loadMesh(dir + "/none.stl", Eigen::Vector3d(1, 1, 1), "w"), InputError);
}
