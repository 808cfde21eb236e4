// PlanarRootSelector on an SE(2) problem: a wall with a gap between start and goal.

#include <fcl/geometry/shape/box.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl_mgs/roots/PlanarRootSelector.h>

#include <catch2/catch.hpp>

using namespace ompl_mgs;
namespace ob = ompl::base;

namespace
{
    // 10 x 10 m room; a wall along x = 5 from y = 0 to y = 8 (gap above), 0.2 m thick, 1 m high.
    // The robot is a disc of radius 0.25 m.
    struct Room
    {
        ob::SpaceInformationPtr si;
        std::vector<WorkspaceObstacle> obstacles;
    };

    Room room()
    {
        Room r;
        auto space = std::make_shared<ob::SE2StateSpace>();
        ob::RealVectorBounds bounds(2);
        bounds.setLow(0.0);
        bounds.setHigh(10.0);
        space->setBounds(bounds);
        r.si = std::make_shared<ob::SpaceInformation>(space);
        r.si->setStateValidityChecker(
            [](const ob::State* s)
            {
                const auto* se2 = s->as<ob::SE2StateSpace::StateType>();
                const double dx = std::max(0.0, std::abs(se2->getX() - 5.0) - 0.1);
                const double dy = std::max(0.0, se2->getY() - 8.0);
                return std::hypot(dx, dy) > 0.25;
            });
        r.si->setup();
        WorkspaceObstacle wall{std::make_shared<fcl::Boxd>(0.2, 8.0, 1.0), Eigen::Isometry3d::Identity()};
        wall.pose.translation() = Eigen::Vector3d(5.0, 4.0, 0.5);
        r.obstacles.push_back(wall);
        return r;
    }

    ob::ScopedState<ob::SE2StateSpace> pose(const Room& r, double x, double y, double yaw)
    {
        ob::ScopedState<ob::SE2StateSpace> s(r.si->getStateSpace());
        s->setXY(x, y);
        s->setYaw(yaw);
        return s;
    }
}  // namespace

TEST_CASE("Planar roots around a wall: near the gap, theta from the nearer end", "[roots][planar]")
{
    const Room r = room();
    PlanarRootSettings settings;
    settings.cellSize = 0.1;
    settings.inflation = 0.25;
    settings.bounds = Eigen::AlignedBox2d(Eigen::Vector2d(0, 0), Eigen::Vector2d(10, 10));
    PlanarRootSelector selector(r.obstacles, settings);
    const auto start = pose(r, 2.0, 2.0, 0.5);
    const auto goal = pose(r, 8.0, 2.0, -1.0);
    RootRequest request{r.si, start.get(), {goal.get()}, nullptr, 9};
    const auto roots = selector.selectRoots(request);
    const RootSelectionStats stats = selector.lastStats();

    REQUIRE(roots.size() >= 2);
    CHECK(roots.size() <= 9);
    CHECK(roots.front() == ob::ScopedState<>(goal));
    CHECK(stats.attractorsFound > 0);
    CHECK(stats.attractorsValid + stats.invalidConfigurations == stats.attractorsFound);
    CHECK(stats.rootsReturned == roots.size());
    const Eigen::Vector2d s(2, 2), g(8, 2);
    bool nearGap = false;
    for (std::size_t i = 1; i < roots.size(); ++i)
    {
        const auto* se2 = roots[i]->as<ob::SE2StateSpace::StateType>();
        CHECK(r.si->isValid(roots[i].get()));
        const Eigen::Vector2d xy(se2->getX(), se2->getY());
        const bool nearerStart = (xy - s).norm() <= (xy - g).norm();
        CHECK(se2->getYaw() == (nearerStart ? 0.5 : -1.0));
        // The BFS from the goal must turn around the wall's top end at (5, 8).
        nearGap = nearGap || (xy - Eigen::Vector2d(5.0, 8.0)).norm() < 1.0;
    }
    CHECK(nearGap);
    // Forward rollout from the start goes over the wall's end: at least one forward attractor is near it.
    bool forwardNearGap = false;
    for (const auto& a : selector.attractors())
        forwardNearGap = forwardNearGap || (a.position - Eigen::Vector2d(5.0, 8.0)).norm() < 1.0;
    CHECK(forwardNearGap);

    // Deterministic.
    PlanarRootSelector other(r.obstacles, settings);
    const auto again = other.selectRoots(request);
    REQUIRE(again.size() == roots.size());
    for (std::size_t i = 0; i < roots.size(); ++i)
        CHECK(again[i].reals() == roots[i].reals());

    SECTION("default bounds from start, goal and obstacles")
    {
        PlanarRootSettings loose = settings;
        loose.bounds.reset();
        PlanarRootSelector auto_bounds(r.obstacles, loose);
        const auto found = auto_bounds.selectRoots(request);
        REQUIRE(auto_bounds.grid() != nullptr);
        CHECK(auto_bounds.grid()->lower().x() <= 2.0 - 1.0);
        CHECK(auto_bounds.grid()->upper().y() >= 8.0 + 1.0);
        for (const auto& root : found)
            CHECK(r.si->isValid(root.get()));
    }
}
