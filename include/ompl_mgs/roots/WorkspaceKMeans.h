#pragma once
// Deterministic k-means in workspace coordinates, used to cut the attractors down to the root budget
// (paper, Algorithm 2, "Cluster"; appendix "Root Selection": the attractor nearest each centroid is kept).
//
// Seeding is k-means++ driven by std::mt19937 (whose output the standard fixes) with our own conversion to
// [0, 1), since std:: distributions differ between standard libraries. Lloyd iterations follow until no
// assignment changes or maxIterations. Ties go to the lower index everywhere. An empty cluster is re-seeded
// with the point farthest from its centroid.

#include <Eigen/Core>
#include <ompl_mgs/PortableRandom.h>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ompl_mgs
{
    struct KMeansResult
    {
        std::vector<Eigen::Vector3d> centroids;  ///< k centroids (fewer when there are fewer points)
        std::vector<std::size_t> assignment;     ///< cluster of each point
        /// For each non-empty cluster, the index of the real point nearest its centroid; sorted ascending.
        std::vector<std::size_t> representatives;
        std::size_t iterations{0};
    };

    /// Clusters points into min(k, points.size()) clusters. With k >= points.size() every point is its own
    /// representative. Same input, same seed: same result, bit for bit.
    KMeansResult workspaceKMeans(const std::vector<Eigen::Vector3d>& points, std::size_t k,
                                 std::uint32_t seed, std::size_t maxIterations = 100);

    /// Indices of the points to keep under a budget (Algorithm 2, last step): all of them when they fit, else
    /// the representative of each of `budget` k-means clusters.
    std::vector<std::size_t> pointsWithinBudget(const std::vector<Eigen::Vector3d>& points, std::size_t budget,
                                                std::uint32_t seed);
}  // namespace ompl_mgs
