// The robots shipped in robots/: groups, end effectors, collision pairs and the claims made in
// docs/robots.md.

#include <catch2/catch.hpp>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fstream>
#include <iterator>
#include <random>

#include <ompl_mgs/InputError.h>
#include <ompl_mgs/robot/RobotModel.h>

#include "robot/RobotTestFiles.h"

using namespace ompl_mgs;
using namespace ompl_mgs_test;

namespace
{
    std::shared_ptr<const RobotModel> shipped(const std::string& name, const std::string& urdfName = "")
    {
        PackageResolver packages;
        packages.useRosPackagePath(false);
        packages.addPackage(name, robotsDir() + "/" + name);
        const std::string dir = robotsDir() + "/" + name + "/";
        return RobotModel::load(dir + (urdfName.empty() ? name + ".urdf" : urdfName), dir + name + ".srdf",
                                packages);
    }

    bool linksCollide(const RobotModel& model, int a, int b, const std::vector<Eigen::Isometry3d>& poses)
    {
        for (const LinkGeometry& ga : model.collisionGeometry(a))
            for (const LinkGeometry& gb : model.collisionGeometry(b))
            {
                fcl::CollisionRequestd request;
                fcl::CollisionResultd result;
                if (fcl::collide(ga.geometry.get(), fcl::Transform3d(poses[a] * ga.origin), gb.geometry.get(),
                                 fcl::Transform3d(poses[b] * gb.origin), request, result))
                    return true;
            }
        return false;
    }

    /// Enabled pairs in collision at positions q.
    std::vector<std::pair<int, int>> selfCollisions(const RobotModel& model, const std::vector<double>& q)
    {
        std::vector<Eigen::Isometry3d> poses(model.linkCount());
        model.forwardKinematics(q.data(), poses.data());
        std::vector<std::pair<int, int>> hits;
        for (const auto& [a, b] : model.selfCollisionPairs())
            if (linksCollide(model, a, b, poses))
                hits.emplace_back(a, b);
        return hits;
    }

    std::vector<double> randomPositions(const RobotModel& model, std::mt19937_64& rng)
    {
        std::vector<double> q(model.variableCount());
        for (std::size_t i = 0; i < q.size(); ++i)
            q[i] =
                std::uniform_real_distribution<double>(model.variableLower(i), model.variableUpper(i))(rng);
        return q;
    }
}  // namespace

TEST_CASE("Panda: groups, end effector, collision-free named poses", "[robot][robots]")
{
    const auto model = shipped("panda");
    CHECK(model->name() == "panda");
    CHECK(model->groupNames() == std::vector<std::string>{"hand", "panda_arm", "panda_arm_hand"});
    const PlanningGroup& arm = model->group("panda_arm");
    REQUIRE(arm.variables.size() == 7);
    for (int i = 0; i < 7; ++i)
        CHECK(model->variableNames()[arm.variables[i]] == "panda_joint" + std::to_string(i + 1));
    CHECK(arm.baseLink == "panda_link0");
    CHECK(arm.tipLink == "panda_link8");
    CHECK(model->group("hand").variables == std::vector<int>{model->variableIndex("panda_finger_joint1")});
    CHECK(model->group("panda_arm_hand").variables.size() == 8);
    CHECK(model->group("panda_arm_hand").tipLink == "panda_hand");
    // Published limits and velocities.
    CHECK(model->variableLower(3) == -3.0718);
    CHECK(model->variableUpper(3) == -0.0698);
    CHECK(model->maxVelocity(0) == 2.175);
    CHECK(model->maxVelocity(6) == 2.61);
    CHECK(model->variableUpper(model->variableIndex("panda_finger_joint1")) == 0.04);

    CHECK(selfCollisions(*model, model->defaultPositions()).empty());
    const std::vector<double> ready{0, -M_PI / 4, 0, -3 * M_PI / 4, 0, M_PI / 2, M_PI / 4, 0.04};
    CHECK(selfCollisions(*model, ready).empty());
    // A folded pose: the hand driven into the upper arm.
    const std::vector<double> folded{0, 0, 0, -3.0, 0, 0.2, 0, 0};
    CHECK_FALSE(selfCollisions(*model, folded).empty());
}

TEST_CASE("Panda SRDF disables only pairs touching in every pose or never colliding", "[robot][robots]")
{
    const auto model = shipped("panda");
    // Compare the SRDF's pairs with an empty SRDF's (all non-adjacent pairs).
    std::ifstream in(robotsDir() + "/panda/panda.urdf");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto unfiltered = RobotModel::fromStrings(text, "<robot name=\"panda\"/>", PackageResolver(), ".");
    std::vector<std::pair<int, int>> disabled;
    for (const auto& pair : unfiltered->selfCollisionPairs())
        if (!model->selfCollisionEnabled(pair.first, pair.second))
            disabled.push_back(pair);
    CHECK(disabled.size() == 17);

    const int link5 = model->linkIndex("panda_link5"), link7 = model->linkIndex("panda_link7");
    std::mt19937_64 rng(99);
    std::vector<Eigen::Isometry3d> poses(model->linkCount());
    for (int trial = 0; trial < 3000; ++trial)
    {
        model->forwardKinematics(randomPositions(*model, rng).data(), poses.data());
        for (const auto& [a, b] : disabled)
        {
            if (a == link5 && b == link7)
            {
                CHECK(linksCollide(*model, a, b, poses));  // the wrist housings always touch
                continue;
            }
            INFO(model->linkName(a) << " - " << model->linkName(b));
            CHECK_FALSE(linksCollide(*model, a, b, poses));
        }
    }
}

TEST_CASE("Meshed Panda: same model, package:// meshes, tessellations covering the primitives",
          "[robot][robots]")
{
    const auto primitives = shipped("panda");
    const auto meshed = shipped("panda", "panda_mesh.urdf");
    REQUIRE(meshed->linkCount() == primitives->linkCount());
    CHECK(meshed->selfCollisionPairs() == primitives->selfCollisionPairs());
    for (std::size_t link = 0; link < meshed->linkCount(); ++link)
    {
        const auto& shapes = meshed->collisionGeometry(link);
        REQUIRE(shapes.size() == primitives->collisionGeometry(link).size());
        for (std::size_t k = 0; k < shapes.size(); ++k)
        {
            const auto* mesh = dynamic_cast<const fcl::BVHModel<fcl::OBBRSSd>*>(shapes[k].geometry.get());
            REQUIRE(mesh != nullptr);
            CHECK(mesh->num_tris >= 12);
            // Covering: the mesh's box holds the primitive's box.
            const auto& primitive = *primitives->collisionGeometry(link)[k].geometry;
            CHECK((mesh->aabb_local.min_.array() <= primitive.aabb_local.min_.array() + 1e-6).all());
            CHECK((mesh->aabb_local.max_.array() >= primitive.aabb_local.max_.array() - 1e-6).all());
        }
    }
    CHECK(selfCollisions(*meshed, meshed->defaultPositions()).empty());
}

TEST_CASE("Ridgeback + UR10e: groups, limits, end effector", "[robot][robots]")
{
    const auto model = shipped("ridgeback_ur10e");
    CHECK(model->groupNames() == std::vector<std::string>{"base", "mobile_manipulator", "ur_arm"});
    const std::vector<std::string> expected{
        "base_x",      "base_y",        "base_theta",    "shoulder_pan_joint", "shoulder_lift_joint",
        "elbow_joint", "wrist_1_joint", "wrist_2_joint", "wrist_3_joint"};
    const PlanningGroup& group = model->group("mobile_manipulator");
    REQUIRE(group.variables.size() == 9);
    for (int i = 0; i < 9; ++i)
        CHECK(model->variableNames()[group.variables[i]] == expected[i]);
    CHECK(group.tipLink == "tool0");
    CHECK(model->group("ur_arm").variables.size() == 6);
    CHECK(model->group("ur_arm").tipLink == "tool0");
    CHECK(model->group("base").variables.size() == 3);
    CHECK(model->variableLower(0) == -5);
    CHECK(model->variableUpper(1) == 5);
    CHECK_FALSE(model->variableBounded(2));
    CHECK(model->variableUpper(model->variableIndex("elbow_joint")) == Approx(M_PI));
    CHECK(model->maxVelocity(model->variableIndex("shoulder_pan_joint")) == Approx(2.0944));
    CHECK(model->maxVelocity(model->variableIndex("wrist_3_joint")) == Approx(3.1416));
    CHECK(selfCollisions(*model, model->defaultPositions()).empty());
    // Arm folded down into the base box.
    std::vector<double> down = model->defaultPositions();
    down[model->variableIndex("shoulder_lift_joint")] = M_PI / 2;
    CHECK_FALSE(selfCollisions(*model, down).empty());
}

TEST_CASE("Planar arm", "[robot][robots]")
{
    const auto model = shipped("planar_arm");
    const PlanningGroup& arm = model->group("arm");
    CHECK(arm.variables == std::vector<int>{0, 1, 2});
    CHECK(arm.tipLink == "tip");
    std::vector<Eigen::Isometry3d> poses(model->linkCount());
    const std::vector<double> q{M_PI / 2, -M_PI / 2, 0};
    model->forwardKinematics(q.data(), poses.data());
    CHECK((poses[model->linkIndex("tip")].translation() - Eigen::Vector3d(0.5, 0.4, 0)).norm() < 1e-12);
    CHECK(selfCollisions(*model, {0, 0, 0}).empty());
    CHECK_FALSE(selfCollisions(*model, {0, 3.0, 3.0}).empty());  // folded back onto itself
}

TEST_CASE("Reach radius bounds every reachable link origin", "[robot][robots]")
{
    std::mt19937_64 rng(1);
    for (const auto& [name, tip] : std::vector<std::pair<std::string, std::string>>{
             {"panda", "panda_link8"}, {"ridgeback_ur10e", "tool0"}, {"planar_arm", "tip"}})
    {
        const auto model = shipped(name);
        const double reach = model->reachRadius(tip);
        std::vector<Eigen::Isometry3d> poses(model->linkCount());
        double farthest = 0;
        for (int trial = 0; trial < 2000; ++trial)
        {
            model->forwardKinematics(randomPositions(*model, rng).data(), poses.data());
            for (std::size_t l = 0; l < model->linkCount(); ++l)
                farthest = std::max(farthest, poses[l].translation().norm());
        }
        INFO(name << " reach " << reach << " farthest sampled " << farthest);
        CHECK(farthest <= reach);
        CHECK(reach < 1.5 * farthest);  // and is not far too loose
    }
    const auto planar = shipped("planar_arm");
    CHECK(planar->reachRadius("tip") == Approx(0.9));
    CHECK(planar->reachRadius("link2") == Approx(0.9));  // links after link2 count too
    CHECK_THROWS_AS(planar->reachRadius("ghost"), InputError);
}
