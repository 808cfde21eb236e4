#include <ompl_mgs/robot/TriangleBvh.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>

namespace ompl_mgs
{
    namespace
    {
        double boxDistanceSquared(const Eigen::Vector3d& p, const Eigen::Vector3d& lower,
                                  const Eigen::Vector3d& upper)
        {
            const Eigen::Vector3d outside = (lower - p).cwiseMax(p - upper).cwiseMax(0.0);
            return outside.squaredNorm();
        }

        /// The point of segment ab closest to p.
        Eigen::Vector3d closestPointOnSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                              const Eigen::Vector3d& b)
        {
            const Eigen::Vector3d ab = b - a;
            const double length2 = ab.squaredNorm();
            if (!(length2 > 0.0))
                return a;
            return a + std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) * ab;
        }
    }  // namespace

    Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                           const Eigen::Vector3d& b, const Eigen::Vector3d& c)
    {
        // Voronoi regions of the vertices, then of the edges, else the face (barycentric projection).
        const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
        const double d1 = ab.dot(ap), d2 = ac.dot(ap);
        if (d1 <= 0.0 && d2 <= 0.0)
            return a;
        const Eigen::Vector3d bp = p - b;
        const double d3 = ab.dot(bp), d4 = ac.dot(bp);
        if (d3 >= 0.0 && d4 <= d3)
            return b;
        const Eigen::Vector3d cp = p - c;
        const double d5 = ab.dot(cp), d6 = ac.dot(cp);
        if (d6 >= 0.0 && d5 <= d6)
            return c;
        const double vc = d1 * d4 - d3 * d2;
        if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
            return a + (d1 / (d1 - d3)) * ab;
        const double vb = d5 * d2 - d1 * d6;
        if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
            return a + (d2 / (d2 - d6)) * ac;
        const double va = d3 * d6 - d5 * d4;
        if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0)
            return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
        const double sum = va + vb + vc;
        const Eigen::Vector3d face = a + (vb / sum) * ab + (vc / sum) * ac;
        if (face.allFinite())
            return face;
        // A degenerate triangle: its closest point is on one of its edges.
        Eigen::Vector3d best = closestPointOnSegment(p, a, b);
        for (const Eigen::Vector3d& q : {closestPointOnSegment(p, b, c), closestPointOnSegment(p, c, a)})
            if ((q - p).squaredNorm() < (best - p).squaredNorm())
                best = q;
        return best;
    }

    TriangleBvh::TriangleBvh(std::vector<Eigen::Vector3d> vertices, std::vector<Triangle> triangles)
        : vertices_(std::move(vertices)), triangles_(std::move(triangles))
    {
        const int n = static_cast<int>(vertices_.size());
        for (const Triangle& t : triangles_)
            for (const int v : t)
                if (v < 0 || v >= n)
                    throw std::invalid_argument("TriangleBvh: triangle refers to a missing vertex");
        if (triangles_.empty())
            return;

        // Vertices at the same position are one vertex for the edge pairing.
        std::vector<int> byPosition(vertices_.size());
        for (int i = 0; i < n; ++i)
            byPosition[static_cast<std::size_t>(i)] = i;
        const auto less = [this](int i, int j)
        {
            const Eigen::Vector3d &a = vertices_[static_cast<std::size_t>(i)],
                                  &b = vertices_[static_cast<std::size_t>(j)];
            return std::tie(a.x(), a.y(), a.z(), i) < std::tie(b.x(), b.y(), b.z(), j);
        };
        std::sort(byPosition.begin(), byPosition.end(), less);
        std::vector<int> canonical(vertices_.size());
        for (std::size_t k = 0; k < byPosition.size(); ++k)
        {
            const int v = byPosition[k];
            const bool same = k > 0 && vertices_[static_cast<std::size_t>(v)] ==
                                           vertices_[static_cast<std::size_t>(byPosition[k - 1])];
            canonical[static_cast<std::size_t>(v)] =
                same ? canonical[static_cast<std::size_t>(byPosition[k - 1])] : v;
        }
        std::vector<std::tuple<int, int, int>> edges;  // (smaller, larger, direction)
        edges.reserve(3 * triangles_.size());
        double signedVolume = 0.0;
        for (const Triangle& t : triangles_)
        {
            const int a = canonical[static_cast<std::size_t>(t[0])],
                      b = canonical[static_cast<std::size_t>(t[1])],
                      c = canonical[static_cast<std::size_t>(t[2])];
            const Eigen::Vector3d &pa = vertices_[static_cast<std::size_t>(t[0])],
                                  &pb = vertices_[static_cast<std::size_t>(t[1])],
                                  &pc = vertices_[static_cast<std::size_t>(t[2])];
            area_ += 0.5 * (pb - pa).cross(pc - pa).norm();
            if (a == b || b == c || c == a)
                continue;  // a collapsed triangle bounds nothing
            signedVolume += pa.dot(pb.cross(pc)) / 6.0;
            for (const auto& [from, to] : {std::make_pair(a, b), std::make_pair(b, c), std::make_pair(c, a)})
                edges.emplace_back(std::min(from, to), std::max(from, to), from < to ? 1 : 0);
        }
        std::sort(edges.begin(), edges.end());
        // Closed: every undirected edge twice, once in each direction.
        closed_ = !edges.empty() && edges.size() % 2 == 0;
        for (std::size_t k = 0; closed_ && k < edges.size(); k += 2)
        {
            const auto& [a0, b0, dir0] = edges[k];
            const auto& [a1, b1, dir1] = edges[k + 1];
            const bool third =
                k + 2 < edges.size() && std::get<0>(edges[k + 2]) == a0 && std::get<1>(edges[k + 2]) == b0;
            closed_ = a0 == a1 && b0 == b1 && dir0 == 0 && dir1 == 1 && !third;
        }
        volume_ = closed_ ? std::abs(signedVolume) : 0.0;

        // Edge-connected pieces: union-find over the triangles that share an edge (sorted above).
        std::vector<int> parent(triangles_.size());
        for (std::size_t t = 0; t < parent.size(); ++t)
            parent[t] = static_cast<int>(t);
        const auto root = [&parent](int t)
        {
            while (parent[static_cast<std::size_t>(t)] != t)
                t = parent[static_cast<std::size_t>(t)] =
                    parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(t)])];
            return t;
        };
        std::vector<std::tuple<int, int, int>> owners;  // (smaller, larger, triangle)
        std::vector<char> live(triangles_.size(), 0);
        for (std::size_t t = 0; t < triangles_.size(); ++t)
        {
            const Triangle& tri = triangles_[t];
            int c[3];
            for (int k = 0; k < 3; ++k)
                c[k] = canonical[static_cast<std::size_t>(tri[static_cast<std::size_t>(k)])];
            if (c[0] == c[1] || c[1] == c[2] || c[2] == c[0])
                continue;
            live[t] = 1;
            for (int k = 0; k < 3; ++k)
                owners.emplace_back(std::min(c[k], c[(k + 1) % 3]), std::max(c[k], c[(k + 1) % 3]),
                                    static_cast<int>(t));
        }
        std::sort(owners.begin(), owners.end());
        for (std::size_t k = 1; k < owners.size(); ++k)
            if (std::get<0>(owners[k]) == std::get<0>(owners[k - 1]) &&
                std::get<1>(owners[k]) == std::get<1>(owners[k - 1]))
                parent[static_cast<std::size_t>(root(std::get<2>(owners[k])))] =
                    root(std::get<2>(owners[k - 1]));
        int pieces = 0;
        for (std::size_t t = 0; t < triangles_.size(); ++t)
            pieces += live[t] && root(static_cast<int>(t)) == static_cast<int>(t) ? 1 : 0;
        connected_ = pieces == 1;

        std::vector<Eigen::Vector3d> centroids;
        centroids.reserve(triangles_.size());
        order_.resize(triangles_.size());
        for (std::size_t i = 0; i < triangles_.size(); ++i)
        {
            const Triangle& t = triangles_[i];
            centroids.push_back((vertices_[static_cast<std::size_t>(t[0])] +
                                 vertices_[static_cast<std::size_t>(t[1])] +
                                 vertices_[static_cast<std::size_t>(t[2])]) /
                                3.0);
            order_[i] = static_cast<std::int32_t>(i);
        }
        nodes_.reserve(2 * triangles_.size());
        nodes_.push_back(Node{});
        build(0, 0, static_cast<int>(triangles_.size()), centroids);
        lower_ = nodes_[0].lower;
        upper_ = nodes_[0].upper;
    }

    void TriangleBvh::build(int index, int first, int count, const std::vector<Eigen::Vector3d>& centroids)
    {
        Eigen::Vector3d lower = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
        Eigen::Vector3d upper = -lower;
        Eigen::Vector3d centreLower = lower, centreUpper = upper;
        for (int k = first; k < first + count; ++k)
        {
            const std::int32_t t = order_[static_cast<std::size_t>(k)];
            for (const int v : triangles_[static_cast<std::size_t>(t)])
            {
                lower = lower.cwiseMin(vertices_[static_cast<std::size_t>(v)]);
                upper = upper.cwiseMax(vertices_[static_cast<std::size_t>(v)]);
            }
            centreLower = centreLower.cwiseMin(centroids[static_cast<std::size_t>(t)]);
            centreUpper = centreUpper.cwiseMax(centroids[static_cast<std::size_t>(t)]);
        }
        nodes_[static_cast<std::size_t>(index)].lower = lower;
        nodes_[static_cast<std::size_t>(index)].upper = upper;
        if (count <= 4)
        {
            nodes_[static_cast<std::size_t>(index)].first = first;
            nodes_[static_cast<std::size_t>(index)].count = count;
            return;
        }
        int axis = 0;
        (centreUpper - centreLower).maxCoeff(&axis);
        const int half = count / 2;
        std::nth_element(order_.begin() + first, order_.begin() + first + half,
                         order_.begin() + first + count,
                         [&](std::int32_t a, std::int32_t b)
                         {
                             const double ca = centroids[static_cast<std::size_t>(a)][axis];
                             const double cb = centroids[static_cast<std::size_t>(b)][axis];
                             return ca < cb || (ca == cb && a < b);
                         });
        // The two children sit next to each other, so an inner node needs only the first one's index.
        const int left = static_cast<int>(nodes_.size());
        nodes_.push_back(Node{});
        nodes_.push_back(Node{});
        nodes_[static_cast<std::size_t>(index)].first = left;
        nodes_[static_cast<std::size_t>(index)].count = 0;
        build(left, first, half, centroids);
        build(left + 1, first + half, count - half, centroids);
    }

    double TriangleBvh::distance(const Eigen::Vector3d& p, double upperBound) const
    {
        if (nodes_.empty())
            return upperBound;
        double best2 = upperBound * upperBound;
        std::int32_t stack[128];
        int top = 0;
        stack[top++] = 0;
        while (top > 0)
        {
            const Node& node = nodes_[static_cast<std::size_t>(stack[--top])];
            if (boxDistanceSquared(p, node.lower, node.upper) >= best2)
                continue;
            if (node.count > 0)
            {
                for (int k = node.first; k < node.first + node.count; ++k)
                {
                    const Triangle& t =
                        triangles_[static_cast<std::size_t>(order_[static_cast<std::size_t>(k)])];
                    const Eigen::Vector3d q = closestPointOnTriangle(
                        p, vertices_[static_cast<std::size_t>(t[0])],
                        vertices_[static_cast<std::size_t>(t[1])], vertices_[static_cast<std::size_t>(t[2])]);
                    best2 = std::min(best2, (q - p).squaredNorm());
                }
                continue;
            }
            const Node& left = nodes_[static_cast<std::size_t>(node.first)];
            const Node& right = nodes_[static_cast<std::size_t>(node.first + 1)];
            const double dl = boxDistanceSquared(p, left.lower, left.upper);
            const double dr = boxDistanceSquared(p, right.lower, right.upper);
            // The nearer child is searched first (pushed last), so the bound shrinks early.
            if (dl < dr)
            {
                stack[top++] = node.first + 1;
                stack[top++] = node.first;
            }
            else
            {
                stack[top++] = node.first;
                stack[top++] = node.first + 1;
            }
        }
        return std::min(upperBound, std::sqrt(best2));
    }

    int TriangleBvh::crossings(const Eigen::Vector3d& p, const Eigen::Vector3d& d) const
    {
        const double scale = std::max(1.0, (upper_ - lower_).norm());
        const Eigen::Vector3d inverse = d.cwiseInverse();
        int count = 0;
        std::int32_t stack[128];
        int top = 0;
        stack[top++] = 0;
        while (top > 0)
        {
            const Node& node = nodes_[static_cast<std::size_t>(stack[--top])];
            // Slab test of the ray against the node's box.
            double tNear = 0.0, tFar = std::numeric_limits<double>::infinity();
            for (int k = 0; k < 3; ++k)
            {
                double t0 = (node.lower[k] - p[k]) * inverse[k];
                double t1 = (node.upper[k] - p[k]) * inverse[k];
                if (t0 > t1)
                    std::swap(t0, t1);
                tNear = std::max(tNear, t0);
                tFar = std::min(tFar, t1);
            }
            if (tNear > tFar * (1.0 + 1e-12) + 1e-12)
                continue;
            if (node.count == 0)
            {
                stack[top++] = node.first;
                stack[top++] = node.first + 1;
                continue;
            }
            for (int k = node.first; k < node.first + node.count; ++k)
            {
                const Triangle& t = triangles_[static_cast<std::size_t>(order_[static_cast<std::size_t>(k)])];
                const Eigen::Vector3d& a = vertices_[static_cast<std::size_t>(t[0])];
                const Eigen::Vector3d e1 = vertices_[static_cast<std::size_t>(t[1])] - a;
                const Eigen::Vector3d e2 = vertices_[static_cast<std::size_t>(t[2])] - a;
                const Eigen::Vector3d h = d.cross(e2);
                const double det = e1.dot(h);
                const double size = e1.norm() * e2.norm();
                if (!(size > 0.0))
                    continue;  // collapsed triangles bound nothing
                const Eigen::Vector3d s = p - a;
                const Eigen::Vector3d q = s.cross(e1);
                if (std::abs(det) <= 1e-12 * size)
                {
                    // Parallel to the ray: only a problem when the ray runs in its plane.
                    if (std::abs(s.dot(e1.cross(e2))) <= 1e-12 * size * scale)
                        return -1;
                    continue;
                }
                const double u = s.dot(h) / det, v = d.dot(q) / det, w = 1.0 - u - v;
                const double along = e2.dot(q) / det;
                const double tolerance = 1e-9;
                if (u < -tolerance || v < -tolerance || w < -tolerance || along < -1e-12 * scale)
                    continue;
                if (u <= tolerance || v <= tolerance || w <= tolerance || along <= 1e-12 * scale)
                    return -1;  // through an edge, a vertex, or from the surface itself
                ++count;
            }
        }
        return count;
    }

    bool TriangleBvh::inside(const Eigen::Vector3d& p) const
    {
        if (!closed_)
            return false;
        if ((p.array() < lower_.array()).any() || (p.array() > upper_.array()).any())
            return false;
        static const double directions[6][3] = {
            {0.5773502691896258, 0.5390056240730364, 0.6133520416036393},
            {-0.8017837257372732, 0.2672612419124244, 0.5345224838248488},
            {0.2357022603955158, -0.9428090415820634, 0.2357022603955158},
            {0.3015113445777636, 0.3015113445777636, -0.9045340337332909},
            {-0.4082482904638631, -0.8164965809277261, -0.4082482904638631},
            {0.9, -0.35, 0.25}};
        for (const auto& direction : directions)
        {
            const int n =
                crossings(p, Eigen::Vector3d(direction[0], direction[1], direction[2]).normalized());
            if (n >= 0)
                return n % 2 == 1;
        }
        return false;
    }
}  // namespace ompl_mgs
