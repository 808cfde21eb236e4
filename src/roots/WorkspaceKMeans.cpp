#include <ompl_mgs/roots/WorkspaceKMeans.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>


namespace
{
    std::size_t nearestCentroid(const Eigen::Vector3d& p, const std::vector<Eigen::Vector3d>& centroids,
                                double* distanceOut = nullptr)
    {
        std::size_t best = 0;
        double bestDistance = std::numeric_limits<double>::infinity();
        for (std::size_t c = 0; c < centroids.size(); ++c)
        {
            const double d = (p - centroids[c]).squaredNorm();
            if (d < bestDistance)
            {
                best = c;
                bestDistance = d;
            }
        }
        if (distanceOut)
            *distanceOut = bestDistance;
        return best;
    }
}  // namespace

ompl_mgs::KMeansResult ompl_mgs::workspaceKMeans(const std::vector<Eigen::Vector3d>& points, std::size_t k,
                                                 std::uint32_t seed, std::size_t maxIterations)
{
    KMeansResult result;
    const std::size_t n = points.size();
    if (k == 0 || n == 0)
        return result;
    if (k >= n)
    {
        result.centroids = points;
        result.assignment.resize(n);
        std::iota(result.assignment.begin(), result.assignment.end(), std::size_t{0});
        result.representatives = result.assignment;
        return result;
    }

    // k-means++: the first centre uniformly, each next one with probability proportional to D(x)^2.
    std::mt19937 rng(seed);
    auto draw = [&rng]() { return uniformUnit(rng); };
    std::vector<Eigen::Vector3d>& centroids = result.centroids;
    centroids.push_back(points[std::min(n - 1, static_cast<std::size_t>(draw() * static_cast<double>(n)))]);
    std::vector<double> weight(n);
    while (centroids.size() < k)
    {
        double total = 0.0;
        for (std::size_t i = 0; i < n; ++i)
        {
            nearestCentroid(points[i], centroids, &weight[i]);
            total += weight[i];
        }
        std::size_t chosen = 0;
        if (total > 0.0)
        {
            const double r = draw() * total;
            double cumulative = 0.0;
            chosen = n - 1;
            for (std::size_t i = 0; i < n; ++i)
            {
                cumulative += weight[i];
                if (r < cumulative && weight[i] > 0.0)
                {
                    chosen = i;
                    break;
                }
            }
            // Rounding can leave r past the last positive weight: take the last point with a positive weight.
            while (weight[chosen] <= 0.0 && chosen > 0)
                --chosen;
        }
        centroids.push_back(points[chosen]);
    }

    // Lloyd iterations.
    result.assignment.assign(n, std::numeric_limits<std::size_t>::max());
    std::vector<Eigen::Vector3d> sums(k);
    std::vector<std::size_t> counts(k);
    for (result.iterations = 0; result.iterations < maxIterations; ++result.iterations)
    {
        bool changed = false;
        for (std::size_t i = 0; i < n; ++i)
        {
            const std::size_t c = nearestCentroid(points[i], centroids);
            changed = changed || c != result.assignment[i];
            result.assignment[i] = c;
        }
        if (!changed)
            break;
        std::fill(sums.begin(), sums.end(), Eigen::Vector3d::Zero());
        std::fill(counts.begin(), counts.end(), 0);
        for (std::size_t i = 0; i < n; ++i)
        {
            sums[result.assignment[i]] += points[i];
            ++counts[result.assignment[i]];
        }
        for (std::size_t c = 0; c < k; ++c)
        {
            if (counts[c] > 0)
            {
                centroids[c] = sums[c] / static_cast<double>(counts[c]);
                continue;
            }
            // Empty cluster: move it onto the point farthest from its own centroid.
            std::size_t farthest = 0;
            double farthestDistance = -1.0;
            for (std::size_t i = 0; i < n; ++i)
            {
                const double d = (points[i] - centroids[result.assignment[i]]).squaredNorm();
                if (d > farthestDistance)
                {
                    farthest = i;
                    farthestDistance = d;
                }
            }
            centroids[c] = points[farthest];
        }
    }

    // After the last centroid update (maxIterations reached), assignments must match the centroids again.
    for (std::size_t i = 0; i < n; ++i)
        result.assignment[i] = nearestCentroid(points[i], centroids);

    // Representatives: the point nearest each centroid among the points assigned to it (a cluster left empty,
    // possible only with duplicate points, has none).
    std::vector<double> bestDistance(k, std::numeric_limits<double>::infinity());
    std::vector<std::size_t> best(k, n);
    for (std::size_t i = 0; i < n; ++i)
    {
        const std::size_t c = result.assignment[i];
        const double d = (points[i] - centroids[c]).squaredNorm();
        if (d < bestDistance[c])
        {
            bestDistance[c] = d;
            best[c] = i;
        }
    }
    for (std::size_t c = 0; c < k; ++c)
        if (best[c] < n)
            result.representatives.push_back(best[c]);
    std::sort(result.representatives.begin(), result.representatives.end());
    return result;
}

std::vector<std::size_t> ompl_mgs::pointsWithinBudget(const std::vector<Eigen::Vector3d>& points,
                                                      std::size_t budget, std::uint32_t seed)
{
    if (points.size() <= budget)
    {
        std::vector<std::size_t> all(points.size());
        std::iota(all.begin(), all.end(), std::size_t{0});
        return all;
    }
    return workspaceKMeans(points, budget, seed).representatives;
}
