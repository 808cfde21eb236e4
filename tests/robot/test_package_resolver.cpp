#include <ompl_mgs/InputError.h>
#include <ompl_mgs/robot/PackageResolver.h>

#include <catch2/catch.hpp>
#include <cstdlib>

#include "robot/RobotTestFiles.h"

using namespace ompl_mgs;
using namespace ompl_mgs_test;

TEST_CASE("PackageResolver resolves package, file, absolute and relative paths", "[robot][package]")
{
    const std::string dir = scratchDir("package_resolver");
    writeFile(dir, "pkgs/my_robot/meshes/a.stl", "x");
    writeFile(dir, "rel/b.stl", "x");
    PackageResolver resolver;
    resolver.useRosPackagePath(false);
    resolver.addPackage("my_robot", dir + "/pkgs/my_robot");

    CHECK(resolver.resolve("package://my_robot/meshes/a.stl", "/nowhere", "w") ==
          dir + "/pkgs/my_robot/meshes/a.stl");
    CHECK(resolver.resolve("file://" + dir + "/rel/b.stl", "/nowhere", "w") == dir + "/rel/b.stl");
    CHECK(resolver.resolve(dir + "/rel/b.stl", "/nowhere", "w") == dir + "/rel/b.stl");
    CHECK(resolver.resolve("rel/b.stl", dir, "w") == dir + "/rel/b.stl");
    CHECK(resolver.resolve("./rel/../rel/b.stl", dir, "w") == dir + "/rel/b.stl");
}

TEST_CASE("PackageResolver reports unknown packages and missing files", "[robot][package]")
{
    const std::string dir = scratchDir("package_resolver_errors");
    writeFile(dir, "pkgs/known/x.stl", "x");
    PackageResolver resolver;
    resolver.useRosPackagePath(false);
    resolver.addPackage("known", dir + "/pkgs/known");
    try
    {
        resolver.resolve("package://unknown/x.stl", dir, "robot.urdf: link 'a'");
        FAIL("no exception");
    }
    catch (const InputError& e)
    {
        CHECK(e.where() == "robot.urdf: link 'a'");
        CHECK(e.problem().find("package 'unknown' not found (searched: ") == 0);
    }
    try
    {
        resolver.resolve("package://known/missing.stl", dir, "w");
        FAIL("no exception");
    }
    catch (const InputError& e)
    {
        CHECK(e.problem() == "file not found: " + dir + "/pkgs/known/missing.stl");
    }
    CHECK_THROWS_AS(resolver.resolve("nothing.stl", dir, "w"), InputError);
    CHECK_THROWS_AS(resolver.resolve("", dir, "w"), InputError);
}

TEST_CASE("package:// paths that leave the package folder are refused", "[robot][package][errors]")
{
    const std::string dir = scratchDir("package_resolver_escape");
    writeFile(dir, "secret.stl", "x");
    writeFile(dir, "pkgs/known/meshes/x.stl", "x");
    PackageResolver resolver;
    resolver.useRosPackagePath(false);
    resolver.addPackage("known", dir + "/pkgs/known");
    // Inside the package, even through "..", is fine.
    CHECK(resolver.resolve("package://known/meshes/../meshes/x.stl", dir, "w") ==
          dir + "/pkgs/known/meshes/x.stl");
    for (const std::string uri :
         {"package://known/../../secret.stl", "package://known/meshes/../../../secret.stl",
          "package://known/..", "package://known//etc/passwd"})
    {
        INFO(uri);
        try
        {
            resolver.resolve(uri, dir, "robot.urdf: link 'a'");
            FAIL("no exception");
        }
        catch (const InputError& e)
        {
            CHECK(e.where() == "robot.urdf: link 'a'");
            CHECK(e.problem() == "'" + uri + "' leaves the folder of package 'known'");
        }
    }
    CHECK_THROWS_WITH(resolver.resolve("package:///meshes/x.stl", dir, "w"),
                      Catch::Contains("names no package"));
    CHECK_THROWS_WITH(resolver.resolve("http://example.com/x.stl", dir, "w"),
                      Catch::Contains("unsupported URI scheme 'http'"));
}

TEST_CASE("PackageResolver searches ROS_PACKAGE_PATH after explicit packages", "[robot][package]")
{
    const std::string dir = scratchDir("package_resolver_ros");
    writeFile(dir, "ws1/alpha/m.stl", "1");
    writeFile(dir, "ws2/alpha/m.stl", "2");
    writeFile(dir, "ws2/beta/m.stl", "3");
    const char* previous = std::getenv("ROS_PACKAGE_PATH");
    const std::string saved = previous ? previous : "";
    setenv("ROS_PACKAGE_PATH", (dir + "/ws1:" + dir + "/ws2").c_str(), 1);

    PackageResolver resolver;
    CHECK(resolver.resolve("package://alpha/m.stl", "", "w") == dir + "/ws1/alpha/m.stl");  // first root wins
    CHECK(resolver.resolve("package://beta/m.stl", "", "w") == dir + "/ws2/beta/m.stl");
    resolver.addPackage("alpha", dir + "/ws2/alpha");
    CHECK(resolver.resolve("package://alpha/m.stl", "", "w") == dir + "/ws2/alpha/m.stl");  // explicit first
    resolver.useRosPackagePath(false);
    CHECK_THROWS_AS(resolver.resolve("package://beta/m.stl", "", "w"), InputError);

    if (previous)
        setenv("ROS_PACKAGE_PATH", saved.c_str(), 1);
    else
        unsetenv("ROS_PACKAGE_PATH");
}
