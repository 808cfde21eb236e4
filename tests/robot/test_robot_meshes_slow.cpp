// Primitive versus meshed Panda: the meshes cover the primitives (every configuration in collision with the
// primitives is in collision with the meshes),
// and the cost of a full self-collision check with each, printed for the benchmark notes.

#include <catch2/catch.hpp>
#include <chrono>
#include <fcl/narrowphase/collision.h>
#include <random>

#include <ompl_mgs/robot/RobotModel.h>

#include "robot/RobotTestFiles.h"

using namespace ompl_mgs;
using namespace ompl_mgs_test;

namespace
{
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
}  // namespace

TEST_CASE("Meshed Panda covers the primitive Panda; check costs", "[robot][robots][slow]")
{
    PackageResolver packages;
    packages.useRosPackagePath(false);
    packages.addPackage("panda", robotsDir() + "/panda");
    const std::string dir = robotsDir() + "/panda/";
    const auto primitives = RobotModel::load(dir + "panda.urdf", dir + "panda.srdf", packages);
    const auto meshes = RobotModel::load(dir + "panda_mesh.urdf", dir + "panda.srdf", packages);
    REQUIRE(primitives->selfCollisionPairs() == meshes->selfCollisionPairs());

    const int samples = 20000;
    std::mt19937_64 rng(2024);
    std::vector<std::vector<double>> configurations(samples,
                                                    std::vector<double>(primitives->variableCount()));
    for (auto& q : configurations)
        for (std::size_t i = 0; i < q.size(); ++i)
            q[i] = std::uniform_real_distribution<double>(primitives->variableLower(i),
                                                          primitives->variableUpper(i))(rng);

    std::vector<Eigen::Isometry3d> poses(primitives->linkCount());
    std::vector<char> primitiveHits, meshHits;
    auto run = [&](const RobotModel& model, std::vector<char>& hits)
    {
        hits.clear();
        const auto start = std::chrono::steady_clock::now();
        for (const auto& q : configurations)
        {
            model.forwardKinematics(q.data(), poses.data());
            for (const auto& [a, b] : model.selfCollisionPairs())
                hits.push_back(linksCollide(model, a, b, poses));
        }
        return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count() /
               samples;
    };
    const double primitiveMicros = run(*primitives, primitiveHits);
    const double meshMicros = run(*meshes, meshHits);
    std::size_t primitiveCount = 0, meshCount = 0, uncovered = 0;
    const auto& pairs = primitives->selfCollisionPairs();
    std::vector<std::size_t> uncoveredPerPair(pairs.size(), 0);
    for (std::size_t k = 0; k < primitiveHits.size(); ++k)
    {
        primitiveCount += primitiveHits[k];
        meshCount += meshHits[k];
        uncovered += primitiveHits[k] && !meshHits[k];
        uncoveredPerPair[k % pairs.size()] += primitiveHits[k] && !meshHits[k];
    }
    for (std::size_t p = 0; p < pairs.size(); ++p)
        if (uncoveredPerPair[p] > 0)
            WARN(primitives->linkName(pairs[p].first)
                 << " - " << primitives->linkName(pairs[p].second) << ": " << uncoveredPerPair[p]
                 << " primitive contacts missed");
    WARN("Panda self-collision check over " << primitives->selfCollisionPairs().size() << " pairs (all pairs "
                                            << "tested, no early exit): primitives " << primitiveMicros
                                            << " us, meshes " << meshMicros << " us; pair contacts "
                                            << primitiveCount << " vs " << meshCount);
    // Mesh-mesh contacts in FCL are surface crossings: a finger wholly inside another link's mesh is missed
    // pairwise (reported above), but the configuration must still be in collision through another pair.
    std::size_t configurationsMissed = 0;
    for (int c = 0; c < samples; ++c)
    {
        bool primitiveAny = false, meshAny = false;
        for (std::size_t p = 0; p < pairs.size(); ++p)
        {
            primitiveAny = primitiveAny || primitiveHits[c * pairs.size() + p];
            meshAny = meshAny || meshHits[c * pairs.size() + p];
        }
        configurationsMissed += primitiveAny && !meshAny;
    }
    CHECK(configurationsMissed == 0);
    CHECK(uncovered < primitiveCount / 20);
    CHECK(meshCount >= primitiveCount);
    CHECK(primitiveCount > 0);
}
