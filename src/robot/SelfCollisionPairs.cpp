// Which link pairs a self-collision check must test.

#include <algorithm>
#include <cmath>
#include <fcl/narrowphase/collision.h>
#include <random>

#include "RobotModelData.h"

namespace ompl_mgs
{
    namespace
    {
        /// Links joined by fixed joints move as one body; returns, per link, the index of its body's top
        /// link.
        std::vector<int> rigidBodies(const RobotModel::Data& d)
        {
            std::vector<int> body(d.linkNames.size());
            body[0] = 0;
            for (const Joint& joint : d.joints)
                body[joint.childLink] =
                    joint.type == JointType::Fixed ? body[joint.parentLink] : joint.childLink;
            return body;
        }

        bool collide(const LinkGeometry& a, const Eigen::Isometry3d& poseA, const LinkGeometry& b,
                     const Eigen::Isometry3d& poseB)
        {
            fcl::CollisionRequestd request;
            fcl::CollisionResultd result;
            const fcl::Transform3d ta = poseA * a.origin;
            const fcl::Transform3d tb = poseB * b.origin;
            return fcl::collide(a.geometry.get(), ta, b.geometry.get(), tb, request, result) > 0;
        }

        bool linksCollide(const RobotModel::Data& d, int a, int b,
                          const std::vector<Eigen::Isometry3d>& poses)
        {
            for (const LinkGeometry& ga : d.geometry[a])
                for (const LinkGeometry& gb : d.geometry[b])
                    if (collide(ga, poses[a], gb, poses[b]))
                        return true;
            return false;
        }

        /// Uniform in [0, 1) from the top 53 bits: the same numbers on every platform and standard library.
        double uniform01(std::mt19937_64& generator)
        {
            return static_cast<double>(generator() >> 11) * (1.0 / 9007199254740992.0);
        }
    }  // namespace

    void computeSelfCollisionPairs(const RobotModel& model, RobotModel::Data& d,
                                   const std::vector<std::pair<int, int>>& disabled, bool haveSrdf)
    {
        const int n = static_cast<int>(d.linkNames.size());
        std::vector<char> enabled(static_cast<std::size_t>(n) * n, 0);
        auto at = [&](int a, int b) -> char& { return enabled[static_cast<std::size_t>(a) * n + b]; };
        for (int a = 0; a < n; ++a)
            for (int b = a + 1; b < n; ++b)
                if (!d.geometry[a].empty() && !d.geometry[b].empty())
                    at(a, b) = 1;

        // Adjacent: same rigid body, or a body and the nearest body above it that has geometry (bodies
        // without geometry are passed through, as MoveIt's setup assistant does).
        const std::vector<int> body = rigidBodies(d);
        std::vector<char> bodyHasGeometry(n, 0);
        for (int l = 0; l < n; ++l)
            if (!d.geometry[l].empty())
                bodyHasGeometry[body[l]] = 1;
        std::vector<int> adjacentBody(n, -1);  // per body: the nearest geometric body above it
        for (int l = 1; l < n; ++l)
        {
            if (body[l] != l)
                continue;
            int above = body[d.joints[l - 1].parentLink];
            while (above != 0 && !bodyHasGeometry[above])
                above = body[d.joints[above - 1].parentLink];
            adjacentBody[l] = above;
        }
        for (int a = 0; a < n; ++a)
            for (int b = a + 1; b < n; ++b)
                if (body[a] == body[b] || adjacentBody[body[a]] == body[b] ||
                    adjacentBody[body[b]] == body[a])
                    at(a, b) = 0;
        for (const auto& [a, b] : disabled)
            at(a, b) = 0;

        if (!haveSrdf)
        {
            std::vector<Eigen::Isometry3d> poses(n);
            std::vector<double> q = model.defaultPositions();
            model.forwardKinematics(q.data(), poses.data());
            for (int a = 0; a < n; ++a)
                for (int b = a + 1; b < n; ++b)
                    if (at(a, b) && linksCollide(d, a, b, poses))
                        at(a, b) = 0;  // in collision at the default pose: MoveIt's "default" rule

            std::vector<char> everCollided(enabled.size(), 0);
            std::mt19937_64 generator(20240613u);
            for (std::size_t s = 0; s < RobotModel::SELF_COLLISION_SAMPLES; ++s)
            {
                for (std::size_t i = 0; i < q.size(); ++i)
                {
                    // Only relative link poses matter: unlimited translations stay at their default.
                    const double lo = d.angle[i] ? -M_PI : d.lower[i];
                    const double hi = d.angle[i] ? M_PI : d.upper[i];
                    if (std::isfinite(lo) && std::isfinite(hi) && (d.bounded[i] || d.angle[i]))
                        q[i] = lo + (hi - lo) * uniform01(generator);
                }
                model.forwardKinematics(q.data(), poses.data());
                for (int a = 0; a < n; ++a)
                    for (int b = a + 1; b < n; ++b)
                        if (at(a, b) && !everCollided[static_cast<std::size_t>(a) * n + b] &&
                            linksCollide(d, a, b, poses))
                            everCollided[static_cast<std::size_t>(a) * n + b] = 1;
            }
            for (int a = 0; a < n; ++a)
                for (int b = a + 1; b < n; ++b)
                    if (!everCollided[static_cast<std::size_t>(a) * n + b])
                        at(a, b) = 0;  // never in collision over the sample: MoveIt's "never" rule
        }

        d.selfCollisionPairs.clear();
        d.selfCollisionMatrix.assign(enabled.size(), 0);
        for (int a = 0; a < n; ++a)
            for (int b = a + 1; b < n; ++b)
                if (at(a, b))
                {
                    d.selfCollisionPairs.emplace_back(a, b);
                    d.selfCollisionMatrix[static_cast<std::size_t>(a) * n + b] = 1;
                    d.selfCollisionMatrix[static_cast<std::size_t>(b) * n + a] = 1;
                }
    }
}  // namespace ompl_mgs
