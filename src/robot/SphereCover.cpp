#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cone.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <ompl_mgs/robot/SphereCover.h>
#include <ompl_mgs/robot/TriangleBvh.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <memory>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace ompl_mgs
{
    namespace
    {
        /// Convex pieces of a body, each given by its corners: a piece lies in a ball when its corners do.
        struct Pieces
        {
            std::vector<Eigen::Vector3d> points;
            std::vector<int> begin{0};

            std::size_t size() const { return begin.size() - 1; }
            void close() { begin.push_back(static_cast<int>(points.size())); }
            /// Largest distance from c to a corner of piece k.
            double reach(std::size_t k, const Eigen::Vector3d& c) const
            {
                double best = 0.0;
                for (int i = begin[k]; i < begin[k + 1]; ++i)
                    best = std::max(best, (points[static_cast<std::size_t>(i)] - c).squaredNorm());
                return std::sqrt(best);
            }
        };

        /// Candidate centres and their depth: distance to the body's boundary, positive inside.
        struct Candidates
        {
            std::vector<Eigen::Vector3d> points;
            std::vector<double> depth;
        };

        struct Picked
        {
            int candidate;
            double radius;
            std::vector<int> pieces;
        };

        constexpr double kHuge = std::numeric_limits<double>::infinity();

        /// Bits set in x (no hardware instruction needed: the build is for plain x86-64).
        int popcount(std::uint64_t x)
        {
            x = x - ((x >> 1) & 0x5555555555555555ull);
            x = (x & 0x3333333333333333ull) + ((x >> 2) & 0x3333333333333333ull);
            x = (x + (x >> 4)) & 0x0f0f0f0f0f0f0f0full;
            return static_cast<int>((x * 0x0101010101010101ull) >> 56);
        }

        /// Bit u of out[u / 64] set when row[u] <= tolerance, for a row of n floats (n a multiple of 64).
        void coverBits(const float* row, std::size_t n, float tolerance, std::uint64_t* out)
        {
            for (std::size_t w = 0; w < n / 64; ++w)
            {
                std::uint64_t bits = 0;
#if defined(__SSE2__)
                const __m128 limit = _mm_set1_ps(tolerance);
                for (int k = 0; k < 16; ++k)
                {
                    const __m128 values = _mm_loadu_ps(row + 64 * w + 4 * k);
                    bits |= static_cast<std::uint64_t>(_mm_movemask_ps(_mm_cmple_ps(values, limit)))
                            << (4 * k);
                }
#else
                for (int k = 0; k < 64; ++k)
                    bits |= static_cast<std::uint64_t>(row[64 * w + k] <= tolerance) << k;
#endif
                out[w] = bits;
            }
        }

        /// Radii a hair larger than the largest corner distance, so rounding cannot leave a corner out.
        double safeRadius(double r)
        {
            return r * (1.0 + 1e-12) + 1e-12;
        }

        /// Inner radius a hair smaller than the depth, 0 when the centre is not inside.
        double safeInner(double depth)
        {
            return depth > 0.0 ? std::max(0.0, depth * (1.0 - 1e-9) - 1e-12) : 0.0;
        }

        /// At most maxCount spheres centred at candidates that together hold the pieces of subset, chosen
        /// greedily for the smallest tolerance (radius minus depth) that allows maxCount.
        std::vector<Picked> greedyCover(const Pieces& pieces, const std::vector<int>& subset,
                                        const Candidates& candidates, int maxCount)
        {
            const std::size_t nc = candidates.points.size(), nu = subset.size();
            // Rows padded to whole 64-bit words with +inf, which no tolerance covers.
            const std::size_t padded = (nu + 63) / 64 * 64;
            std::vector<float> slack(nc * padded, std::numeric_limits<float>::infinity());
            for (std::size_t c = 0; c < nc; ++c)
                for (std::size_t u = 0; u < nu; ++u)
                    slack[c * padded + u] = static_cast<float>(
                        pieces.reach(static_cast<std::size_t>(subset[u]), candidates.points[c]) -
                        candidates.depth[c]);
            // Every piece needs some candidate (lo); one candidate can take all (hi).
            float lo = -std::numeric_limits<float>::infinity(), hi = std::numeric_limits<float>::infinity();
            for (std::size_t u = 0; u < nu; ++u)
            {
                float best = std::numeric_limits<float>::infinity();
                for (std::size_t c = 0; c < nc; ++c)
                    best = std::min(best, slack[c * padded + u]);
                lo = std::max(lo, best);
            }
            for (std::size_t c = 0; c < nc; ++c)
            {
                float worst = -std::numeric_limits<float>::infinity();
                for (std::size_t u = 0; u < nu; ++u)
                    worst = std::max(worst, slack[c * padded + u]);
                hi = std::min(hi, worst);
            }

            const std::size_t words = (nu + 63) / 64;
            std::vector<std::uint64_t> covers(nc * words), uncovered(words);
            std::vector<int> chosen;
            const auto greedy = [&](float tolerance) -> bool
            {
                for (std::size_t c = 0; c < nc; ++c)
                    coverBits(slack.data() + c * padded, padded, tolerance, covers.data() + c * words);
                std::fill(uncovered.begin(), uncovered.end(), ~std::uint64_t{0});
                if (nu % 64 != 0)
                    uncovered.back() = (std::uint64_t{1} << (nu % 64)) - 1;
                chosen.clear();
                std::size_t left = nu;
                while (left > 0)
                {
                    if (static_cast<int>(chosen.size()) >= maxCount)
                        return false;
                    int best = -1, bestGain = 0;
                    for (std::size_t c = 0; c < nc; ++c)
                    {
                        int gain = 0;
                        for (std::size_t w = 0; w < words; ++w)
                            gain += popcount(covers[c * words + w] & uncovered[w]);
                        if (gain > bestGain)
                        {
                            bestGain = gain;
                            best = static_cast<int>(c);
                        }
                    }
                    if (best < 0)
                        return false;  // a piece no candidate reaches at this tolerance
                    chosen.push_back(best);
                    for (std::size_t w = 0; w < words; ++w)
                        uncovered[w] &= ~covers[static_cast<std::size_t>(best) * words + w];
                    left -= static_cast<std::size_t>(bestGain);
                }
                return true;
            };
            float low = lo, high = std::max(lo, hi);
            // A tenth of a millimetre (relative to metres-sized bodies) is as fine as the tolerance needs.
            for (int iteration = 0; iteration < 12 && high - low > 2e-5f + 1e-3f * std::abs(high);
                 ++iteration)
            {
                const float middle = 0.5f * (low + high);
                if (greedy(middle))
                    high = middle;
                else
                    low = middle;
            }
            if (!greedy(high))
                greedy(std::numeric_limits<float>::infinity());  // float ties at hi: one sphere takes all

            // Each piece goes to the chosen sphere it needs least of; radii are then exact.
            std::vector<Picked> picked;
            for (const int c : chosen)
                picked.push_back({c, 0.0, {}});
            for (std::size_t u = 0; u < nu; ++u)
            {
                std::size_t best = 0;
                for (std::size_t k = 1; k < picked.size(); ++k)
                    if (slack[static_cast<std::size_t>(picked[k].candidate) * padded + u] <
                        slack[static_cast<std::size_t>(picked[best].candidate) * padded + u])
                        best = k;
                picked[best].pieces.push_back(subset[u]);
            }
            std::vector<Picked> kept;
            for (Picked& p : picked)
            {
                if (p.pieces.empty())
                    continue;
                for (const int k : p.pieces)
                    p.radius = std::max(
                        p.radius, pieces.reach(static_cast<std::size_t>(k),
                                               candidates.points[static_cast<std::size_t>(p.candidate)]));
                p.radius = safeRadius(p.radius);
                kept.push_back(std::move(p));
            }
            return kept;
        }

        /// Grid centres through a box [lower, upper], an odd number per axis (so the mid-planes are among
        /// them), about target points in all.
        std::vector<Eigen::Vector3d> oddGrid(const Eigen::Vector3d& lower, const Eigen::Vector3d& upper,
                                             double target, double& step)
        {
            const Eigen::Vector3d extent = (upper - lower).cwiseMax(0.0);
            const double volume = std::max(extent.prod(), 1e-30);
            double spacing = std::cbrt(volume / std::max(1.0, target));
            // Flat boxes: spacing from the area (or length) that is there.
            if (extent.minCoeff() < spacing)
            {
                Eigen::Vector3d sorted = extent;
                std::sort(sorted.data(), sorted.data() + 3);
                spacing = sorted[1] < 1e-12 ? sorted[2] / std::max(1.0, target)
                                            : std::sqrt(sorted[1] * sorted[2] / std::max(1.0, target));
                spacing = std::max(spacing, 1e-9);
            }
            int count[3];
            for (int k = 0; k < 3; ++k)
                count[k] = 2 * static_cast<int>(std::floor(extent[k] / (2.0 * spacing) + 0.5)) + 1;
            std::vector<Eigen::Vector3d> points;
            points.reserve(static_cast<std::size_t>(count[0]) * count[1] * count[2]);
            step = 0.0;
            for (int k = 0; k < 3; ++k)
                step = std::max(step, extent[k] / count[k]);
            const Eigen::Vector3d centre = 0.5 * (lower + upper);
            for (int i = 0; i < count[0]; ++i)
                for (int j = 0; j < count[1]; ++j)
                    for (int k = 0; k < count[2]; ++k)
                    {
                        const Eigen::Vector3d offset(i - (count[0] - 1) / 2, j - (count[1] - 1) / 2,
                                                     k - (count[2] - 1) / 2);
                        points.push_back(
                            centre + offset.cwiseProduct(Eigen::Vector3d(
                                         extent[0] / count[0], extent[1] / count[1], extent[2] / count[2])));
                    }
            return points;
        }

        using DepthFunction = std::function<double(const Eigen::Vector3d&)>;

        /// A sphere of a level being built: its centre, the centre's depth and the pieces it holds.
        struct Placed
        {
            Eigen::Vector3d centre;
            double depth;  ///< of the centre (signed, positive inside)
            std::vector<int> pieces;
            double radius{0.0};
        };

        double reachOf(const Pieces& pieces, const std::vector<int>& mine, const Eigen::Vector3d& c)
        {
            double r = 0.0;
            for (const int k : mine)
                r = std::max(r, pieces.reach(static_cast<std::size_t>(k), c));
            return r;
        }

        /// Moves a sphere's centre by pattern search (steps along the axes, halved when none helps) to lower
        /// radius - depth, how far it can reach past the body, for the pieces it holds.
        void refine(const Pieces& pieces, Placed& sphere, const DepthFunction& depth, double step)
        {
            double best = reachOf(pieces, sphere.pieces, sphere.centre) - sphere.depth;
            for (int evaluations = 0; step > 1e-5 && evaluations < 120;)
            {
                bool moved = false;
                for (int axis = 0; axis < 3 && !moved; ++axis)
                    for (const double sign : {1.0, -1.0})
                    {
                        Eigen::Vector3d trial = sphere.centre;
                        trial[axis] += sign * step;
                        const double trialDepth = depth(trial);
                        const double value = reachOf(pieces, sphere.pieces, trial) - trialDepth;
                        ++evaluations;
                        if (value < best - 1e-9)
                        {
                            sphere.centre = trial;
                            sphere.depth = trialDepth;
                            best = value;
                            moved = true;
                            break;
                        }
                    }
                if (!moved)
                    step *= 0.5;
            }
        }

        /// From the greedy picks: alternately move every centre (refine) and give every piece to the sphere
        /// that needs to reach least past the body for it, keeping the best level seen (a min-max Lloyd
        /// iteration). Radii are exact for the final assignment.
        std::vector<Placed> improve(const Pieces& pieces, const std::vector<Picked>& picked,
                                    const Candidates& candidates, const DepthFunction& depth, double step)
        {
            std::vector<Placed> level;
            for (const Picked& p : picked)
                level.push_back({candidates.points[static_cast<std::size_t>(p.candidate)],
                                 candidates.depth[static_cast<std::size_t>(p.candidate)], p.pieces});
            const auto worst = [&](std::vector<Placed>& spheres)
            {
                double w = -kHuge;
                for (Placed& s : spheres)
                {
                    s.radius = reachOf(pieces, s.pieces, s.centre);
                    if (!s.pieces.empty())
                        w = std::max(w, s.radius - s.depth);
                }
                return w;
            };
            std::vector<Placed> best = level;
            double bestWorst = worst(best);
            std::vector<int> all;
            for (const Placed& s : level)
                all.insert(all.end(), s.pieces.begin(), s.pieces.end());
            std::sort(all.begin(), all.end());
            for (int round = 0; round < 6; ++round)
            {
                for (Placed& s : level)
                    if (!s.pieces.empty())
                        refine(pieces, s, depth, step);
                for (Placed& s : level)
                    s.pieces.clear();
                for (const int k : all)
                {
                    std::size_t to = 0;
                    double need = kHuge;
                    for (std::size_t i = 0; i < level.size(); ++i)
                    {
                        const double n =
                            pieces.reach(static_cast<std::size_t>(k), level[i].centre) - level[i].depth;
                        if (n < need)
                        {
                            need = n;
                            to = i;
                        }
                    }
                    level[to].pieces.push_back(k);
                }
                const double w = worst(level);
                if (w < bestWorst - 1e-9)
                {
                    bestWorst = w;
                    best = level;
                }
                else
                    break;
                step *= 0.5;
            }
            std::vector<Placed> kept;
            for (Placed& s : best)
                if (!s.pieces.empty())
                {
                    s.radius = safeRadius(s.radius);
                    kept.push_back(std::move(s));
                }
            return kept;
        }

        CoverSphere sphereOf(const Placed& p, bool innerBalls)
        {
            return {p.centre, p.radius, innerBalls ? safeInner(p.depth) : 0.0};
        }

        /// The two levels of a cover from pieces and candidates (the greedy cover above, then again under
        /// each coarse sphere); depth gives the signed depth of any point, spacing the candidates' grid step.
        void coverPieces(const Pieces& pieces, const Candidates& candidates, const DepthFunction& depth,
                         double spacing, const CoverSettings& settings, bool innerBalls, BodyCover& cover)
        {
            std::vector<int> all(pieces.size());
            for (std::size_t k = 0; k < all.size(); ++k)
                all[k] = static_cast<int>(k);
            cover.fineBegin.assign(1, 0);
            for (const Placed& parent :
                 improve(pieces, greedyCover(pieces, all, candidates, settings.coarseSpheres), candidates,
                         depth, 0.5 * spacing))
            {
                cover.coarse.push_back(sphereOf(parent, innerBalls));
                cover.coarseOvershoot = std::max(cover.coarseOvershoot, parent.radius - parent.depth);
                // Fine centres from a finer grid through the coarse sphere's own pieces.
                Eigen::Vector3d lower = Eigen::Vector3d::Constant(kHuge);
                Eigen::Vector3d upper = -lower;
                for (const int k : parent.pieces)
                    for (int i = pieces.begin[static_cast<std::size_t>(k)];
                         i < pieces.begin[static_cast<std::size_t>(k) + 1]; ++i)
                    {
                        lower = lower.cwiseMin(pieces.points[static_cast<std::size_t>(i)]);
                        upper = upper.cwiseMax(pieces.points[static_cast<std::size_t>(i)]);
                    }
                double fineSpacing = 0.0;
                Candidates near;
                for (const Eigen::Vector3d& p : oddGrid(lower, upper, 0.5 * settings.candidates, fineSpacing))
                {
                    const double d = depth(p);
                    if (d >= -0.5 * fineSpacing)
                    {
                        near.points.push_back(p);
                        near.depth.push_back(d);
                    }
                }
                near.points.push_back(parent.centre);
                near.depth.push_back(parent.depth);
                for (const Placed& child :
                     improve(pieces, greedyCover(pieces, parent.pieces, near, settings.finePerCoarse), near,
                             depth, 0.5 * fineSpacing))
                {
                    cover.fine.push_back(sphereOf(child, innerBalls));
                    cover.fineOvershoot = std::max(cover.fineOvershoot, child.radius - child.depth);
                }
                cover.fineBegin.push_back(static_cast<int>(cover.fine.size()));
            }
        }

        /// Signed depth of a point (positive inside) from the offsets q of a box-like body (q > 0 outside
        /// along that axis): exact inside and outside.
        template <int N>
        double depthFromOffsets(const Eigen::Matrix<double, N, 1>& q)
        {
            return q.maxCoeff() > 0.0 ? -q.cwiseMax(0.0).norm() : -q.maxCoeff();
        }

        /// Candidates inside a convex primitive (grid points with positive depth), and the cover built on
        /// them.
        void coverPrimitive(const Pieces& pieces, const Eigen::Vector3d& half, const DepthFunction& depth,
                            const CoverSettings& settings, BodyCover& cover)
        {
            Candidates candidates;
            double spacing = 0.0;
            for (const Eigen::Vector3d& p : oddGrid(-half, half, settings.candidates, spacing))
            {
                const double d = depth(p);
                if (d > 0.0)
                {
                    candidates.points.push_back(p);
                    candidates.depth.push_back(d);
                }
            }
            if (candidates.points.empty())
            {
                candidates.points.push_back(Eigen::Vector3d::Zero());
                candidates.depth.push_back(std::max(0.0, depth(Eigen::Vector3d::Zero())));
            }
            coverPieces(pieces, candidates, depth, spacing, settings, true, cover);
        }

        BodyCover sphereCover(double r)
        {
            BodyCover cover;
            cover.interior = BodyCover::Interior::Solid;
            cover.bound = {Eigen::Vector3d::Zero(), safeRadius(r), safeInner(r)};
            cover.coarse = {cover.bound};
            cover.fine = {cover.bound};
            cover.fineBegin = {0, 1};
            cover.volume = 4.0 / 3.0 * M_PI * r * r * r;
            cover.method = "sphere (exact)";
            return cover;
        }

        /// Centres on the axis: every point within r of the segment [from, to] along z is within
        /// sqrt(r^2 + (step/2)^2) of the nearest of centres step apart that include both ends.
        BodyCover capsuleCover(double r, double length, const CoverSettings& settings)
        {
            if (!(length > 0.0))
                return sphereCover(r);
            BodyCover cover;
            cover.interior = BodyCover::Interior::Solid;
            cover.bound = {Eigen::Vector3d::Zero(), safeRadius(0.5 * length + r), 0.0};
            cover.volume = M_PI * r * r * length + 4.0 / 3.0 * M_PI * r * r * r;
            cover.method = "capsule chain";
            cover.hasBox = true;
            cover.boxHalf = Eigen::Vector3d(r, r, 0.5 * length + r);
            // The fewest spheres for a 6% (coarse) or 1% (fine) radius excess, within the settings.
            const auto count = [r](double span, double excess, int most)
            {
                int segments = 1;
                while (segments < most &&
                       std::sqrt(r * r + std::pow(span / (2.0 * segments), 2)) > (1.0 + excess) * r)
                    ++segments;
                return segments;
            };
            const int coarseSegments = count(length, 0.06, std::max(1, settings.coarseSpheres - 1));
            const double step = length / coarseSegments;
            const double coarseRadius = safeRadius(std::sqrt(r * r + 0.25 * step * step));
            cover.fineBegin.assign(1, 0);
            for (int k = 0; k <= coarseSegments; ++k)
            {
                const double z = -0.5 * length + k * step;
                cover.coarse.push_back({Eigen::Vector3d(0, 0, z), coarseRadius, safeInner(r)});
                // Under it, the axial stretch nearer to it than to its neighbours.
                const double from = std::max(-0.5 * length, z - 0.5 * step);
                const double to = std::min(0.5 * length, z + 0.5 * step);
                const int fineSegments = count(to - from, 0.01, std::max(1, settings.finePerCoarse - 1));
                const double fineStep = (to - from) / fineSegments;
                const double fineRadius = safeRadius(std::sqrt(r * r + 0.25 * fineStep * fineStep));
                for (int j = 0; j <= fineSegments; ++j)
                    cover.fine.push_back(
                        {Eigen::Vector3d(0, 0, from + j * fineStep), fineRadius, safeInner(r)});
                cover.fineBegin.push_back(static_cast<int>(cover.fine.size()));
                cover.fineOvershoot = std::max(cover.fineOvershoot, fineRadius - r);
            }
            cover.coarseOvershoot = coarseRadius - r;
            return cover;
        }

        BodyCover boxCover(const Eigen::Vector3d& side, const CoverSettings& settings)
        {
            BodyCover cover;
            cover.interior = BodyCover::Interior::Solid;
            const Eigen::Vector3d half = 0.5 * side;
            cover.bound = {Eigen::Vector3d::Zero(), safeRadius(half.norm()), 0.0};
            cover.volume = side.prod();
            cover.method = "box cells";
            cover.hasBox = true;
            cover.boxHalf = half;
            // Cells of about equal sides; a cell's eight corners hold it.
            const double cell = std::cbrt(std::max(cover.volume, 1e-30) / settings.pieces);
            int n[3];
            for (int k = 0; k < 3; ++k)
                n[k] = std::max(1, static_cast<int>(std::lround(side[k] / std::max(cell, 1e-12))));
            Pieces pieces;
            for (int i = 0; i < n[0]; ++i)
                for (int j = 0; j < n[1]; ++j)
                    for (int k = 0; k < n[2]; ++k)
                    {
                        for (int corner = 0; corner < 8; ++corner)
                        {
                            const int index[3] = {i + (corner & 1), j + ((corner >> 1) & 1),
                                                  k + ((corner >> 2) & 1)};
                            Eigen::Vector3d p;
                            for (int a = 0; a < 3; ++a)
                                p[a] = index[a] == n[a] ? half[a] : -half[a] + side[a] * index[a] / n[a];
                            pieces.points.push_back(p);
                        }
                        pieces.close();
                    }
            coverPrimitive(
                pieces, half,
                [half](const Eigen::Vector3d& p) { return depthFromOffsets<3>(p.cwiseAbs() - half); },
                settings, cover);
            return cover;
        }

        /// Wedge cells of a solid of revolution about z between radius 0 and outer(z) for z in [-h/2, h/2]:
        /// the outer corners are pushed out to r / cos(half the sector angle), so the cells hold the curved
        /// surface. Used for cylinders (and, conservatively, cones through their bounding cylinder).
        Pieces revolutionCells(double r, double h, int sectors, int rings, int slabs)
        {
            Pieces pieces;
            const double push = 1.0 / std::cos(M_PI / sectors);
            for (int s = 0; s < slabs; ++s)
                for (int ring = 0; ring < rings; ++ring)
                    for (int sector = 0; sector < sectors; ++sector)
                    {
                        const double z0 = -0.5 * h + h * s / slabs,
                                     z1 = s + 1 == slabs ? 0.5 * h : -0.5 * h + h * (s + 1) / slabs;
                        const double r0 = r * ring / rings, r1 = r * (ring + 1) / rings * push;
                        for (const double a :
                             {2.0 * M_PI * sector / sectors, 2.0 * M_PI * (sector + 1) / sectors})
                            for (const double radius : {r0, r1})
                                for (const double z : {z0, z1})
                                    pieces.points.emplace_back(radius * std::cos(a), radius * std::sin(a), z);
                        pieces.close();
                    }
            return pieces;
        }

        BodyCover cylinderCover(double r, double h, const CoverSettings& settings)
        {
            BodyCover cover;
            cover.interior = BodyCover::Interior::Solid;
            cover.bound = {Eigen::Vector3d::Zero(), safeRadius(std::sqrt(r * r + 0.25 * h * h)), 0.0};
            cover.volume = M_PI * r * r * h;
            cover.method = "cylinder cells";
            cover.hasBox = true;
            cover.boxHalf = Eigen::Vector3d(r, r, 0.5 * h);
            const int sectors = 32, rings = 3;
            const int slabs =
                std::clamp(static_cast<int>(std::lround(settings.pieces / double(sectors * rings))), 1,
                           std::max(1, static_cast<int>(std::ceil(h / (0.25 * r)))));
            coverPrimitive(
                revolutionCells(r, h, sectors, rings, slabs), Eigen::Vector3d(r, r, 0.5 * h),
                [r, h](const Eigen::Vector3d& p) {
                    return depthFromOffsets<2>(
                        Eigen::Vector2d(p.head<2>().norm() - r, std::abs(p.z()) - 0.5 * h));
                },
                settings, cover);
            return cover;
        }

        /// FCL's cone: base of radius r at z = -h/2, apex at z = +h/2. Covered through its bounding cylinder
        /// (conservative); inner balls from the cone's own depth.
        BodyCover coneCover(double r, double h, const CoverSettings& settings)
        {
            BodyCover cover;
            cover.interior = BodyCover::Interior::Solid;
            cover.bound = {Eigen::Vector3d::Zero(), safeRadius(std::sqrt(r * r + 0.25 * h * h)), 0.0};
            cover.volume = M_PI * r * r * h / 3.0;
            cover.method = "cone (bounding cylinder cells)";
            cover.hasBox = true;
            cover.boxHalf = Eigen::Vector3d(r, r, 0.5 * h);
            // Depth from the cone's (radius, height) cross-section, a triangle.
            const auto depth = [r, h](const Eigen::Vector3d& p)
            {
                const Eigen::Vector3d q(p.head<2>().norm(), p.z(), 0.0);
                const Eigen::Vector3d a(0, -0.5 * h, 0), b(r, -0.5 * h, 0), c(0, 0.5 * h, 0);
                const bool inside = q.y() >= -0.5 * h && q.x() <= r * (0.5 * h - q.y()) / h;
                if (!inside)
                    return -(closestPointOnTriangle(q, a, b, c) - q).norm();
                const double slant = std::sqrt(h * h + r * r);
                return std::min(q.y() + 0.5 * h, -((q.x() - r) * h + (q.y() + 0.5 * h) * r) / slant);
            };
            const int slabs = std::max(1, static_cast<int>(std::ceil(h / (0.25 * r))));
            coverPrimitive(revolutionCells(r, h, 32, 3, std::min(slabs, 12)), Eigen::Vector3d(r, r, 0.5 * h),
                           depth, settings, cover);
            return cover;
        }

        BodyCover meshCover(const fcl::BVHModel<fcl::OBBRSSd>& model, const CoverSettings& settings)
        {
            std::vector<Eigen::Vector3d> vertices(model.vertices, model.vertices + model.num_vertices);
            std::vector<TriangleBvh::Triangle> triangles;
            triangles.reserve(static_cast<std::size_t>(model.num_tris));
            for (int t = 0; t < model.num_tris; ++t)
                triangles.push_back({static_cast<int>(model.tri_indices[t][0]),
                                     static_cast<int>(model.tri_indices[t][1]),
                                     static_cast<int>(model.tri_indices[t][2])});
            const TriangleBvh bvh(vertices, triangles);

            BodyCover cover;
            cover.interior =
                bvh.closed() ? BodyCover::Interior::ClosedSurface : BodyCover::Interior::OpenSurface;
            cover.volume = bvh.volume();
            cover.method = bvh.closed() ? "closed mesh sub-triangles" : "open mesh sub-triangles";
            const Eigen::Vector3d centre = 0.5 * (bvh.lower() + bvh.upper());
            double bound = 0.0;
            for (const Eigen::Vector3d& v : vertices)
                bound = std::max(bound, (v - centre).norm());
            cover.bound = {centre, safeRadius(bound), 0.0};

            // Sub-triangles no longer than edge: each triangle is halved across its longest edge until it is
            // short enough (long thin triangles give a row of pieces, not a grid). A sub-triangle lies in a
            // ball when its corners do.
            const double edge = std::sqrt(8.0 * std::max(bvh.area(), 1e-30) / settings.pieces);
            Pieces pieces;
            std::vector<std::array<Eigen::Vector3d, 3>> stack;
            for (const auto& t : triangles)
            {
                stack.push_back({vertices[static_cast<std::size_t>(t[0])],
                                 vertices[static_cast<std::size_t>(t[1])],
                                 vertices[static_cast<std::size_t>(t[2])]});
                while (!stack.empty())
                {
                    const std::array<Eigen::Vector3d, 3> tri = stack.back();
                    stack.pop_back();
                    int longest = 0;
                    double length = 0.0;
                    for (int k = 0; k < 3; ++k)
                    {
                        const double l = (tri[(k + 1) % 3] - tri[k]).norm();
                        if (l > length)
                        {
                            length = l;
                            longest = k;
                        }
                    }
                    if (length <= edge || pieces.size() > 64u * static_cast<std::size_t>(settings.pieces))
                    {
                        pieces.points.insert(pieces.points.end(), tri.begin(), tri.end());
                        pieces.close();
                        continue;
                    }
                    const Eigen::Vector3d &a = tri[longest], &b = tri[(longest + 1) % 3],
                                          &c = tri[(longest + 2) % 3];
                    const Eigen::Vector3d middle = 0.5 * (a + b);
                    stack.push_back({a, middle, c});
                    stack.push_back({middle, b, c});
                }
            }

            // Candidates: grid points inside (depth = distance to the surface), and points outside within
            // about one spacing of the surface (for thin parts and open meshes).
            const Eigen::Vector3d extent = bvh.upper() - bvh.lower();
            const double fill =
                bvh.closed() ? std::clamp(bvh.volume() / std::max(extent.prod(), 1e-30), 0.05, 1.0) : 1.0;
            double spacing = 0.0;
            const std::vector<Eigen::Vector3d> grid =
                oddGrid(bvh.lower(), bvh.upper(), settings.candidates / fill, spacing);
            const auto depth = [&bvh](const Eigen::Vector3d& p)
            {
                const double d = bvh.distance(p);
                return bvh.inside(p) ? d : -d;
            };
            Candidates candidates;
            for (const Eigen::Vector3d& p : grid)
            {
                const double d = depth(p);
                if (d < -0.5 * spacing)
                    continue;
                candidates.points.push_back(p);
                candidates.depth.push_back(d);
            }
            if (candidates.points.empty())  // degenerate (flat or tiny) meshes
            {
                candidates.points.push_back(vertices.front());
                candidates.depth.push_back(0.0);
            }
            coverPieces(pieces, candidates, depth, spacing, settings, bvh.closed(), cover);

            // The box: the mesh's own axes or its principal axes, whichever holds it in less volume.
            Eigen::Vector3d mean = Eigen::Vector3d::Zero();
            for (const Eigen::Vector3d& v : vertices)
                mean += v / static_cast<double>(vertices.size());
            Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
            for (const Eigen::Vector3d& v : vertices)
                covariance += (v - mean) * (v - mean).transpose();
            const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> principal(covariance);
            Eigen::Matrix3d axes = principal.eigenvectors();
            if (axes.determinant() < 0.0)
                axes.col(0) = -axes.col(0);
            for (const Eigen::Matrix3d& rotation : {Eigen::Matrix3d(Eigen::Matrix3d::Identity()), axes})
            {
                Eigen::Vector3d lo = Eigen::Vector3d::Constant(kHuge), hi = -lo;
                for (const Eigen::Vector3d& v : vertices)
                {
                    const Eigen::Vector3d local = rotation.transpose() * v;
                    lo = lo.cwiseMin(local);
                    hi = hi.cwiseMax(local);
                }
                const Eigen::Vector3d half =
                    0.5 * (hi - lo) * (1.0 + 1e-12) + Eigen::Vector3d::Constant(1e-12);
                if (!cover.hasBox || half.prod() < cover.boxHalf.prod())
                {
                    cover.hasBox = true;
                    cover.boxRotation = rotation;
                    cover.boxCenter = rotation * (0.5 * (lo + hi));
                    cover.boxHalf = half;
                }
            }

            // Surface points spread over the mesh: farthest-point order from the vertex nearest the centre.
            cover.connectedSurface = bvh.connected();
            std::vector<double> gap(vertices.size(), kHuge);
            std::size_t next = 0;
            for (std::size_t v = 1; v < vertices.size(); ++v)
                if ((vertices[v] - centre).squaredNorm() < (vertices[next] - centre).squaredNorm())
                    next = v;
            while (cover.surfacePoints.size() < 32 && cover.surfacePoints.size() < vertices.size())
            {
                cover.surfacePoints.push_back(vertices[next]);
                std::size_t farthest = 0;
                for (std::size_t v = 0; v < vertices.size(); ++v)
                {
                    gap[v] = std::min(gap[v], (vertices[v] - vertices[next]).squaredNorm());
                    if (gap[v] > gap[farthest])
                        farthest = v;
                }
                if (!(gap[farthest] > 0.0))
                    break;
                next = farthest;
            }
            return cover;
        }

        BodyCover boundOnlyCover(const fcl::CollisionGeometryd& geometry)
        {
            BodyCover cover;
            const fcl::AABBd& box = geometry.aabb_local;
            cover.bound = {0.5 * (box.min_ + box.max_), safeRadius(0.5 * (box.max_ - box.min_).norm()), 0.0};
            cover.coarse = {cover.bound};
            cover.fine = {cover.bound};
            cover.fineBegin = {0, 1};
            cover.coarseOvershoot = cover.fineOvershoot = 2.0 * cover.bound.radius;
            cover.method = "bounding sphere";
            return cover;
        }

        /// Whether p (in the geometry's frame) is inside the body, as FCL sees solids and closed meshes.
        std::function<bool(const Eigen::Vector3d&)> insideTest(const fcl::CollisionGeometryd& geometry,
                                                               std::shared_ptr<TriangleBvh>& bvh)
        {
            switch (geometry.getNodeType())
            {
                case fcl::GEOM_BOX:
                {
                    const Eigen::Vector3d half = 0.5 * static_cast<const fcl::Boxd&>(geometry).side;
                    return [half](const Eigen::Vector3d& p)
                    {
                        return (p.cwiseAbs().array() <= half.array()).all();
                    };
                }
                case fcl::GEOM_SPHERE:
                {
                    const double r = static_cast<const fcl::Sphered&>(geometry).radius;
                    return [r](const Eigen::Vector3d& p)
                    {
                        return p.norm() <= r;
                    };
                }
                case fcl::GEOM_CYLINDER:
                {
                    const auto& c = static_cast<const fcl::Cylinderd&>(geometry);
                    const double r = c.radius, h = c.lz;
                    return [r, h](const Eigen::Vector3d& p)
                    {
                        return p.head<2>().norm() <= r && std::abs(p.z()) <= 0.5 * h;
                    };
                }
                case fcl::GEOM_CAPSULE:
                {
                    const auto& c = static_cast<const fcl::Capsuled&>(geometry);
                    const double r = c.radius, h = c.lz;
                    return [r, h](const Eigen::Vector3d& p)
                    {
                        const Eigen::Vector3d axis(0, 0, std::clamp(p.z(), -0.5 * h, 0.5 * h));
                        return (p - axis).norm() <= r;
                    };
                }
                case fcl::GEOM_CONE:
                {
                    const auto& c = static_cast<const fcl::Coned&>(geometry);
                    const double r = c.radius, h = c.lz;
                    return [r, h](const Eigen::Vector3d& p)
                    {
                        return std::abs(p.z()) <= 0.5 * h && p.head<2>().norm() <= r * (0.5 * h - p.z()) / h;
                    };
                }
                default:
                    break;
            }
            if (const auto* model = dynamic_cast<const fcl::BVHModel<fcl::OBBRSSd>*>(&geometry))
            {
                std::vector<Eigen::Vector3d> vertices(model->vertices, model->vertices + model->num_vertices);
                std::vector<TriangleBvh::Triangle> triangles;
                for (int t = 0; t < model->num_tris; ++t)
                    triangles.push_back({static_cast<int>(model->tri_indices[t][0]),
                                         static_cast<int>(model->tri_indices[t][1]),
                                         static_cast<int>(model->tri_indices[t][2])});
                bvh = std::make_shared<TriangleBvh>(std::move(vertices), std::move(triangles));
                const TriangleBvh* tree = bvh.get();
                return [tree](const Eigen::Vector3d& p)
                {
                    return tree->inside(p);
                };
            }
            return [](const Eigen::Vector3d&)
            {
                return false;
            };
        }
    }  // namespace

    namespace
    {
        BodyCover computeCover(const fcl::CollisionGeometryd& geometry, const CoverSettings& settings);

        /// Points on a primitive's surface, spread over it (contact proofs test them against the other body).
        std::vector<Eigen::Vector3d> primitiveSurface(const fcl::CollisionGeometryd& geometry)
        {
            std::vector<Eigen::Vector3d> points;
            const auto ring = [&](double r, double z)
            {
                for (int k = 0; k < 8; ++k)
                    points.emplace_back(r * std::cos(k * M_PI / 4.0), r * std::sin(k * M_PI / 4.0), z);
            };
            switch (geometry.getNodeType())
            {
                case fcl::GEOM_BOX:
                {
                    const Eigen::Vector3d half = 0.5 * static_cast<const fcl::Boxd&>(geometry).side;
                    for (int i = -1; i <= 1; ++i)
                        for (int j = -1; j <= 1; ++j)
                            for (int k = -1; k <= 1; ++k)
                                if (i != 0 || j != 0 || k != 0)
                                    points.push_back(half.cwiseProduct(Eigen::Vector3d(i, j, k)));
                    break;
                }
                case fcl::GEOM_SPHERE:
                {
                    const double r = static_cast<const fcl::Sphered&>(geometry).radius;
                    ring(r, 0.0);
                    for (const double z : {-r, r})
                        points.emplace_back(0.0, 0.0, z);
                    break;
                }
                case fcl::GEOM_CYLINDER:
                case fcl::GEOM_CAPSULE:
                {
                    const bool capsule = geometry.getNodeType() == fcl::GEOM_CAPSULE;
                    const double r = capsule ? static_cast<const fcl::Capsuled&>(geometry).radius
                                             : static_cast<const fcl::Cylinderd&>(geometry).radius;
                    const double h = capsule ? static_cast<const fcl::Capsuled&>(geometry).lz
                                             : static_cast<const fcl::Cylinderd&>(geometry).lz;
                    for (const double z : {-0.5 * h, 0.0, 0.5 * h})
                        ring(r, z);
                    for (const double z : {-0.5 * h, 0.5 * h})
                        points.emplace_back(0.0, 0.0, capsule ? z + std::copysign(r, z) : z);
                    break;
                }
                case fcl::GEOM_CONE:
                {
                    const auto& cone = static_cast<const fcl::Coned&>(geometry);
                    ring(cone.radius, -0.5 * cone.lz);
                    points.emplace_back(0.0, 0.0, 0.5 * cone.lz);
                    points.emplace_back(0.0, 0.0, -0.5 * cone.lz);
                    break;
                }
                default:
                    break;
            }
            return points;
        }
    }  // namespace

    BodyCover computeBodyCover(const fcl::CollisionGeometryd& geometry, const CoverSettings& settings)
    {
        BodyCover cover = computeCover(geometry, settings);
        if (cover.interior == BodyCover::Interior::Solid)
        {
            cover.surfacePoints = primitiveSurface(geometry);
            cover.connectedSurface = true;  // a convex solid's boundary is one piece
        }
        return cover;
    }

    namespace
    {
        BodyCover computeCover(const fcl::CollisionGeometryd& geometry, const CoverSettings& settings)
        {
            switch (geometry.getNodeType())
            {
                case fcl::GEOM_BOX:
                    return boxCover(static_cast<const fcl::Boxd&>(geometry).side, settings);
                case fcl::GEOM_SPHERE:
                    return sphereCover(static_cast<const fcl::Sphered&>(geometry).radius);
                case fcl::GEOM_CAPSULE:
                {
                    const auto& capsule = static_cast<const fcl::Capsuled&>(geometry);
                    return capsuleCover(capsule.radius, capsule.lz, settings);
                }
                case fcl::GEOM_CYLINDER:
                {
                    const auto& cylinder = static_cast<const fcl::Cylinderd&>(geometry);
                    return cylinderCover(cylinder.radius, cylinder.lz, settings);
                }
                case fcl::GEOM_CONE:
                {
                    const auto& cone = static_cast<const fcl::Coned&>(geometry);
                    return coneCover(cone.radius, cone.lz, settings);
                }
                default:
                    break;
            }
            if (const auto* model = dynamic_cast<const fcl::BVHModel<fcl::OBBRSSd>*>(&geometry))
                if (model->num_tris > 0)
                    return meshCover(*model, settings);
            return boundOnlyCover(geometry);
        }

    }  // namespace

    CoverVolume measureCoverVolume(const BodyCover& cover, const fcl::CollisionGeometryd& geometry, bool fine,
                                   int samplesPerAxis)
    {
        std::shared_ptr<TriangleBvh> bvh;
        const auto inBody = insideTest(geometry, bvh);
        const std::vector<CoverSphere>& spheres = fine ? cover.fine : cover.coarse;
        Eigen::Vector3d lower = cover.bound.center - Eigen::Vector3d::Constant(cover.bound.radius);
        Eigen::Vector3d upper = cover.bound.center + Eigen::Vector3d::Constant(cover.bound.radius);
        for (const CoverSphere& s : spheres)
        {
            lower = lower.cwiseMin(s.center - Eigen::Vector3d::Constant(s.radius));
            upper = upper.cwiseMax(s.center + Eigen::Vector3d::Constant(s.radius));
        }
        const Eigen::Vector3d step = (upper - lower) / samplesPerAxis;
        const double cell = step.prod();
        CoverVolume volume;
        for (int i = 0; i < samplesPerAxis; ++i)
            for (int j = 0; j < samplesPerAxis; ++j)
                for (int k = 0; k < samplesPerAxis; ++k)
                {
                    const Eigen::Vector3d p =
                        lower + step.cwiseProduct(Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5));
                    const bool body = inBody(p);
                    bool covered = false;
                    for (const CoverSphere& s : spheres)
                        if ((p - s.center).squaredNorm() <= s.radius * s.radius)
                        {
                            covered = true;
                            break;
                        }
                    volume.body += body ? cell : 0.0;
                    volume.coverOutside += covered && !body ? cell : 0.0;
                    volume.bodyUncovered += body && !covered ? cell : 0.0;
                }
        // The body's own volume is known exactly for solids and closed meshes.
        if (cover.volume > 0.0)
            volume.body = cover.volume;
        return volume;
    }
}  // namespace ompl_mgs
