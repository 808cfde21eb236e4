// The plan view's building blocks: the JSON writer's bytes, FCL geometry as drawable shapes, and the page
// around the data.

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cone.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/halfspace.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <ompl_mgs/view/JsonWriter.h>
#include <ompl_mgs/view/PlanView.h>
#include <ompl_mgs/view/ViewShape.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

using namespace ompl_mgs;

TEST_CASE("JsonWriter: separators, escapes that keep a <script> whole, shortest numbers", "[view]")
{
    JsonWriter json;
    json.beginObject();
    json.key("a").value(1);
    json.key("b")
        .beginArray()
        .value(0.1)
        .value(-2.5)
        .value(std::numeric_limits<double>::quiet_NaN())
        .endArray();
    json.key("c").value("say \"hi\"</script>&\n");
    json.key("d").beginObject().endObject();
    json.key("e").value(true);
    json.endObject();
    CHECK(
        json.text() ==
        "{\"a\":1,\"b\":[0.1,-2.5,null],\"c\":\"say \\\"hi\\\"\\u003c/script\\u003e\\u0026\\u000a\",\"d\":{},"
        "\"e\":true}");
}

TEST_CASE("JsonWriter: base64 of little-endian bytes", "[view]")
{
    CHECK(JsonWriter::encodeBase64({'M', 'a', 'n'}) == "TWFu");
    CHECK(JsonWriter::encodeBase64({'M', 'a'}) == "TWE=");
    CHECK(JsonWriter::encodeBase64({'M'}) == "TQ==");
    CHECK(JsonWriter::encodeBase64({}).empty());
    JsonWriter json;
    json.beginArray();
    json.base64(std::vector<float>{1.0f});                // 00 00 80 3f
    json.base64(std::vector<std::uint32_t>{0x01020304});  // 04 03 02 01
    json.base64(std::vector<std::uint16_t>{0x8001});      // 01 80
    json.endArray();
    CHECK(json.text() == "[\"AACAPw==\",\"BAMCAQ==\",\"AYA=\"]");
}

TEST_CASE("viewShape: primitives by their FCL dimensions, meshes by their triangles", "[view]")
{
    CHECK(viewShape(fcl::Boxd(0.1, 0.2, 0.3)) == ViewShape{"box", {0.1, 0.2, 0.3}, {}, {}});
    CHECK(viewShape(fcl::Sphered(0.5)) == ViewShape{"sphere", {0.5}, {}, {}});
    CHECK(viewShape(fcl::Cylinderd(0.1, 0.4)) == ViewShape{"cylinder", {0.1, 0.4}, {}, {}});
    CHECK(viewShape(fcl::Capsuled(0.07, 0.12)) == ViewShape{"capsule", {0.07, 0.12}, {}, {}});
    CHECK(viewShape(fcl::Coned(0.2, 0.3)) == ViewShape{"cone", {0.2, 0.3}, {}, {}});

    fcl::BVHModel<fcl::OBBRSSd> mesh;
    mesh.beginModel();
    mesh.addTriangle(fcl::Vector3d(0, 0, 0), fcl::Vector3d(1, 0, 0), fcl::Vector3d(0, 1, 0));
    mesh.addTriangle(fcl::Vector3d(1, 0, 0), fcl::Vector3d(1, 1, 0), fcl::Vector3d(0, 1, 0));
    mesh.endModel();
    const ViewShape m = viewShape(mesh);
    CHECK(m.kind == "mesh");
    REQUIRE(m.vertices.size() == 18);  // addTriangle keeps three vertices per triangle
    REQUIRE(m.triangles.size() == 6);
    for (std::size_t k = 0; k < 3; ++k)
    {
        const std::uint32_t v = m.triangles[3 + k];
        const float expected[3][3] = {{1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
        CHECK(m.vertices[3 * v] == expected[k][0]);
        CHECK(m.vertices[3 * v + 1] == expected[k][1]);
        CHECK(m.vertices[3 * v + 2] == expected[k][2]);
    }

    // A square pyramid: one quad (two triangles) and four triangles.
    auto points = std::make_shared<const std::vector<fcl::Vector3d>>(
        std::vector<fcl::Vector3d>{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 1}});
    auto faces = std::make_shared<const std::vector<int>>(
        std::vector<int>{4, 0, 3, 2, 1, 3, 0, 1, 4, 3, 1, 2, 4, 3, 2, 3, 4, 3, 3, 0, 4});
    const ViewShape pyramid = viewShape(fcl::Convexd(points, 5, faces));
    CHECK(pyramid.kind == "mesh");
    CHECK(pyramid.vertices.size() == 15);
    CHECK(pyramid.triangles ==
          std::vector<std::uint32_t>{0, 3, 2, 0, 2, 1, 0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4});

    // No finite form: the bounds the geometry reports.
    fcl::Halfspaced half(fcl::Vector3d(0, 0, 1), 0.0);
    half.computeLocalAABB();
    CHECK(viewShape(half).kind == "bounds");
    CHECK(viewShape(half).size.size() == 6);
}

TEST_CASE("planViewHtml: one page with three.js, the viewer and the data inline, nothing left to fill",
          "[view]")
{
    PlanViewData view;
    view.planner = "MGS";
    view.scene = "/some/where/scene<1>.yaml";
    view.notes = {"a note with </script> in it"};
    const std::string page = planViewHtml(view);
    CHECK(page.find("@@") == std::string::npos);
    CHECK(page.find("<title>MGS on scene&lt;1&gt;.yaml - ompl_mgs plan view</title>") != std::string::npos);
    // Nothing inlined ends a script element early ("</script") or makes the parser skip its end ("<!--").
    std::size_t closed = 0;
    for (std::size_t at = page.find("</script"); at != std::string::npos; at = page.find("</script", at + 1))
        ++closed;
    CHECK(closed == 4);
    CHECK(page.find("<!--", page.find("<script")) == std::string::npos);
    CHECK(page.find("id=\"three-module\">/**\n * @license") != std::string::npos);
    CHECK(page.find("\"format\":\"ompl_mgs.plan_view\",\"version\":1") != std::string::npos);
    CHECK(page.find("Permission is hereby granted") != std::string::npos);  // three.js's licence
    // Nothing to fetch: the page works offline.
    CHECK(page.find("src=\"http") == std::string::npos);
    CHECK(page.find("href=\"http") == std::string::npos);
    CHECK(planViewHtml(view) == page);
}
