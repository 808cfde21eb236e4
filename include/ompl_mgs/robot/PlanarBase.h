#pragma once
// A planning group's mobile base, found from the URDF: the group's variables that translate the robot along
// the world's x and y axes before any rotation (two prismatic joints, or a planar joint), and the footprint
// of the links they carry and no arm joint moves (their collision geometry seen from above, and its height
// band). Used to route the base around obstacles in heuristics (roots/FloorDistanceField).

#include <ompl_mgs/robot/RobotModel.h>

#include <optional>
#include <vector>

namespace ompl_mgs
{
    struct PlanarBase
    {
        /// Positions of the base's x and y among the group's variables (its states' copyToReals order).
        int xVariable{-1};
        int yVariable{-1};
        /// Radius of the largest circle around the base origin inside the footprint (metres; 0 when the base
        /// carries no geometry), and the height band of the footprint's geometry in the world.
        double inscribedRadius{0.0};
        /// Radius of the smallest circle around the base origin that holds the footprint's bounding box: the
        /// room the base needs to turn on the spot.
        double circumscribedRadius{0.0};
        double zMin{0.0};
        double zMax{0.0};
        /// Joint limits of x and y (infinite when unbounded).
        double xLower{0.0}, xUpper{0.0}, yLower{0.0}, yUpper{0.0};
    };

    /// The group's planar base, or none when the group has no variables that move it along world x and y.
    std::optional<PlanarBase> findPlanarBase(const RobotModel& robot, const PlanningGroup& group);

    /// Highest point of the robot's collision geometry at these positions (model variable order): exact for
    /// boxes, spheres, cylinders, capsules, cones and meshes; -infinity for a robot without geometry.
    double robotTop(const RobotModel& robot, const std::vector<double>& positions);
}  // namespace ompl_mgs
