// The cover checker's motion bounds (CoverChecker.h, internal to the scene module), which certified motions
// rest on: over any segment of a straight joint motion, no point of a body's cover sphere travels farther
// than the bound (against the world: in the planning frame; a self pair: one body in the other's frame),
// measured as the length of the point's path sampled finely. The local bound (from the poses at the
// segment's ends) must hold too, and be tighter than the global one.

#include <ompl_mgs/PortableRandom.h>
#include <ompl_mgs/robot/PackageResolver.h>
#include <ompl_mgs/robot/RobotModel.h>
#include <ompl_mgs/scene/CollisionWorld.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "CoverChecker.h"
#include "scene/TinyArm.h"

using namespace ompl_mgs;

namespace
{
    struct Robot
    {
        std::shared_ptr<const RobotModel> model;
        std::string group;
    };

    Robot load(const std::string& name)
    {
        PackageResolver packages;
        packages.addPackage("panda", std::string(OMPL_MGS_SOURCE_DIR) + "/robots/panda");
        const std::string root = std::string(OMPL_MGS_SOURCE_DIR) + "/robots/";
        if (name == "tiny")
            return {ompl_mgs_test::tinyArm(), "arm"};
        if (name == "panda_mesh")
            return {RobotModel::load(root + "panda/panda_mesh.urdf", root + "panda/panda.srdf", packages),
                    "panda_arm"};
        return {RobotModel::load(root + "ridgeback_ur10e/ridgeback_ur10e.urdf",
                                 root + "ridgeback_ur10e/ridgeback_ur10e.srdf", packages),
                "mobile_manipulator"};
    }

    /// Every collision body moving, every enabled self pair, an empty world.
    std::unique_ptr<CoverChecker> checkerOf(const RobotModel& model, const PlanningGroup& group)
    {
        std::vector<CoverChecker::Body> bodies;
        std::vector<int> firstBody(model.linkCount() + 1, 0);
        for (std::size_t link = 0; link < model.linkCount(); ++link)
        {
            firstBody[link] = static_cast<int>(bodies.size());
            for (std::size_t g = 0; g < model.collisionGeometry(link).size(); ++g)
                bodies.push_back({static_cast<int>(link), static_cast<int>(g), true});
        }
        firstBody[model.linkCount()] = static_cast<int>(bodies.size());
        std::vector<std::pair<int, int>> pairs;
        for (const auto& [a, b] : model.selfCollisionPairs())
            for (int i = firstBody[static_cast<std::size_t>(a)]; i < firstBody[static_cast<std::size_t>(a) + 1]; ++i)
                for (int j = firstBody[static_cast<std::size_t>(b)]; j < firstBody[static_cast<std::size_t>(b) + 1];
                     ++j)
                    pairs.emplace_back(i, j);
        return std::make_unique<CoverChecker>(model, bodies, pairs, 0.0, std::make_shared<const CollisionWorld>(),
                                              group.variables);
    }

    /// The link below the last joint the two links' paths from the root share (the root when none).
    int commonAncestor(const RobotModel& model, int a, int b)
    {
        const auto path = [&](int link)
        {
            std::vector<int> joints;
            for (int j = model.parentJointOfLink(static_cast<std::size_t>(link)); j >= 0;
                 j = model.parentJointOfLink(static_cast<std::size_t>(model.joint(static_cast<std::size_t>(j)).parentLink)))
                joints.push_back(j);
            std::reverse(joints.begin(), joints.end());
            return joints;
        };
        const std::vector<int> pa = path(a), pb = path(b);
        std::size_t shared = 0;
        while (shared < pa.size() && shared < pb.size() && pa[shared] == pb[shared])
            ++shared;
        if (shared == 0)
            return pa.empty() ? a : model.joint(static_cast<std::size_t>(pa[0])).parentLink;
        return model.joint(static_cast<std::size_t>(pa[shared - 1])).childLink;
    }

    /// Points of a sphere: its centre and 26 points on its surface.
    std::vector<Eigen::Vector3d> spherePoints(const CoverSphere& s)
    {
        std::vector<Eigen::Vector3d> points{s.center};
        for (int x = -1; x <= 1; ++x)
            for (int y = -1; y <= 1; ++y)
                for (int z = -1; z <= 1; ++z)
                    if (x || y || z)
                        points.push_back(s.center + s.radius * Eigen::Vector3d(x, y, z).normalized());
        return points;
    }
}  // namespace

TEST_CASE("No cover point travels farther over a segment than the global and local motion bounds",
          "[scene][covers][motion]")
{
    const std::string name = GENERATE(std::string("tiny"), std::string("panda_mesh"), std::string("ridgeback"));
    CAPTURE(name);
    const Robot robot = load(name);
    const RobotModel& model = *robot.model;
    const PlanningGroup& group = model.group(robot.group);
    const std::unique_ptr<CoverChecker> covers = checkerOf(model, group);
    const std::size_t n = group.variables.size();
    const std::size_t terms = covers->motionTerms().size();
    std::mt19937 engine(3);
    std::vector<double> from = model.defaultPositions(), to = from, at = from, steps(n), suffix(terms);
    std::vector<double> levers0(terms), levers1(terms);
    std::vector<Eigen::Isometry3d> poses(model.linkCount()), poses0(model.linkCount()), poses1(model.linkCount());
    const auto place = [&](double t, std::vector<Eigen::Isometry3d>& out)
    {
        for (const int v : group.variables)
            at[static_cast<std::size_t>(v)] =
                from[static_cast<std::size_t>(v)] + t * (to[static_cast<std::size_t>(v)] - from[static_cast<std::size_t>(v)]);
        model.forwardKinematics(at.data(), out.data());
    };
    int tighter = 0, compared = 0;
    for (int m = 0; m < 60; ++m)
    {
        // A motion of up to 3 rad per joint (bases up to 1.5 m), and a segment of it.
        for (std::size_t k = 0; k < n; ++k)
        {
            const auto v = static_cast<std::size_t>(group.variables[k]);
            const double lo = std::max(model.variableLower(v), -3.0), hi = std::min(model.variableUpper(v), 3.0);
            from[v] = lo + (hi - lo) * uniformUnit(engine);
            to[v] = std::clamp(from[v] + 3.0 * (uniformUnit(engine) - 0.5), lo, hi);
            steps[k] = std::abs(to[v] - from[v]);
        }
        double t0 = uniformUnit(engine), t1 = uniformUnit(engine);
        if (t0 > t1)
            std::swap(t0, t1);
        if (m % 3 == 0)
            t0 = 0.0, t1 = 1.0;
        const double span = t1 - t0;
        covers->motionSuffix(steps.data(), suffix.data());
        place(t0, poses0);
        place(t1, poses1);
        for (int t = 0; t < static_cast<int>(covers->treeCount()); ++t)
        {
            covers->treeLevers(t, poses0.data(), levers0.data());
            covers->treeLevers(t, poses1.data(), levers1.data());
        }
        // The bounds of each entry, then each entry's farthest travelling sampled point.
        const std::size_t world = covers->worldEntries(), self = covers->selfPairCount();
        std::vector<double> global(world + self), local(world + self), travel(world + self, 0.0);
        const auto localOf = [&](const CoverChecker::TermSpan& part)
        { return covers->localMotion(part, levers0.data(), levers1.data(), steps.data(), suffix.data(), span); };
        for (std::size_t i = 0; i < world + self; ++i)
        {
            const double* coefficients = i < world ? covers->worldMotion(i) : covers->selfMotion(i - world);
            double g = 0.0;
            for (std::size_t k = 0; k < n; ++k)
                if (steps[k] != 0.0)
                    g += steps[k] * coefficients[k];
            global[i] = span * g;
            if (i < world)
                local[i] = span * localOf(covers->worldTerms(i));
            else
            {
                const auto& [a, b] = covers->selfTerms(i - world);
                local[i] = span * (localOf(a) + localOf(b));
            }
        }
        // Paths sampled 400 times along the segment: a world entry's points in the planning frame, a self
        // pair's in the frame of the link both bodies hang from (the joints above it move them together).
        const int samples = 400;
        struct Follow
        {
            int tree, frame;
            std::vector<Eigen::Vector3d> last;
            std::vector<double> length;
        };
        std::vector<std::vector<Follow>> follows(world + self);
        for (std::size_t i = 0; i < world + self; ++i)
        {
            if (i < world)
                follows[i].push_back({covers->worldTerms(i).tree, -1, {}, {}});
            else
            {
                const auto& [a, b] = covers->selfTerms(i - world);
                const int frame = commonAncestor(model, covers->treeLink(a.tree), covers->treeLink(b.tree));
                follows[i].push_back({a.tree, frame, {}, {}});
                follows[i].push_back({b.tree, frame, {}, {}});
            }
        }
        for (int s = 0; s <= samples; ++s)
        {
            place(t0 + span * s / samples, poses);
            for (auto& entry : follows)
                for (Follow& f : entry)
                {
                    const Eigen::Isometry3d& link = poses[static_cast<std::size_t>(covers->treeLink(f.tree))];
                    const Eigen::Isometry3d pose =
                        f.frame < 0 ? link : poses[static_cast<std::size_t>(f.frame)].inverse() * link;
                    std::vector<Eigen::Vector3d> points = spherePoints(covers->treeBound(f.tree));
                    for (Eigen::Vector3d& p : points)
                        p = pose * p;
                    if (s == 0)
                        f.length.assign(points.size(), 0.0);
                    else
                        for (std::size_t k = 0; k < points.size(); ++k)
                            f.length[k] += (points[k] - f.last[k]).norm();
                    f.last = std::move(points);
                }
        }
        for (std::size_t i = 0; i < world + self; ++i)
            for (const Follow& f : follows[i])
                travel[i] += *std::max_element(f.length.begin(), f.length.end());
        for (std::size_t i = 0; i < world + self; ++i)
        {
            CAPTURE(m, i, span, travel[i], local[i], global[i]);
            REQUIRE(travel[i] <= local[i] + 1e-9);
            REQUIRE(local[i] <= global[i] + 1e-12);
            if (global[i] > 1e-6)
            {
                ++compared;
                tighter += local[i] < 0.9 * global[i] ? 1 : 0;
            }
        }
    }
    CHECK(tighter > compared / 4);
}
