#include <ompl_mgs/InputError.h>
#include <ompl_mgs/roots/OccupancyGrid3D.h>

#include <algorithm>
#include <cmath>
#include <limits>

ompl_mgs::OccupancyGrid3D::OccupancyGrid3D(const Eigen::Vector3d& lower, const Eigen::Vector3d& upper,
                                           double resolution)
    : lower_(lower), resolution_(resolution)
{
    if (!(resolution > 0.0) || !std::isfinite(resolution))
        throw InputError("OccupancyGrid3D: resolution",
                         "must be positive, got " + std::to_string(resolution));
    if (!lower.allFinite() || !upper.allFinite() || !(upper.array() > lower.array()).all())
        throw InputError("OccupancyGrid3D: bounds", "upper must exceed lower in x, y and z");
    double cells = 1.0;
    for (int d = 0; d < 3; ++d)
    {
        // A tiny tolerance keeps an exact multiple of the resolution from gaining a cell by rounding.
        const double n = std::ceil((upper[d] - lower[d]) / resolution - 1e-9);
        size_[d] = static_cast<int>(std::max(1.0, std::min(n, 2147483647.0)));
        cells *= size_[d];
    }
    if (cells > static_cast<double>(std::numeric_limits<int>::max()))
        throw InputError("OccupancyGrid3D: resolution", "the grid would have more than 2^31 cells");
    occupied_.assign(static_cast<std::size_t>(cells), 0);
}

Eigen::Vector3i ompl_mgs::OccupancyGrid3D::cell(std::size_t index) const
{
    const std::size_t nx = static_cast<std::size_t>(size_.x());
    const std::size_t ny = static_cast<std::size_t>(size_.y());
    return Eigen::Vector3i(static_cast<int>(index % nx), static_cast<int>((index / nx) % ny),
                           static_cast<int>(index / (nx * ny)));
}

Eigen::Vector3i ompl_mgs::OccupancyGrid3D::cellOf(const Eigen::Vector3d& p) const
{
    const Eigen::Vector3d scaled = (p - lower_) / resolution_;
    // Clamp before converting so far-away points cannot overflow int.
    return scaled.array().floor().max(-1e9).min(1e9).cast<int>().matrix();
}

Eigen::Vector3i ompl_mgs::OccupancyGrid3D::clampedCellOf(const Eigen::Vector3d& p) const
{
    Eigen::Vector3i c = cellOf(p);
    for (int d = 0; d < 3; ++d)
        c[d] = std::min(std::max(c[d], 0), size_[d] - 1);
    return c;
}

std::size_t ompl_mgs::OccupancyGrid3D::occupiedCount() const
{
    return static_cast<std::size_t>(std::count(occupied_.begin(), occupied_.end(), std::uint8_t{1}));
}
