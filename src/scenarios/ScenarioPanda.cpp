#include <ompl_mgs/scenarios/ScenarioPanda.h>
#include <ompl_mgs/scenarios/ScenarioSceneBuilder.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace ompl_mgs
{
    namespace
    {
        constexpr double PI = 3.14159265358979323846;
        /// Board and wall thickness of shelves and cages.
        constexpr double PLANK = 0.02;
        /// The hand extends this far beyond panda_hand's origin along its z axis (finger tips).
        constexpr double HAND_LENGTH = 0.11;

        ScenarioBox box(double x0, double x1, double y0, double y1, double z0, double z1)
        {
            ScenarioBox b;
            b.lower = Eigen::Vector3d(x0, y0, z0);
            b.upper = Eigen::Vector3d(x1, y1, z1);
            return b;
        }

        /// The table the robot stands on: its top just below the base, so the arm cannot sweep under it.
        void addRobotTable(ScenarioSceneBuilder& builder, double x0, double x1, double y0, double y1)
        {
            builder.addAlignedBox("robot_table", {x0, y0, -0.041}, {x1, y1, -0.001});
        }

        /// A horizontal reach along +x (into a shelf or a cage).
        ScenarioEndpoint forwardReach(std::vector<ScenarioBox> regions)
        {
            ScenarioEndpoint e;
            e.kind = ScenarioEndpoint::Kind::Reach;
            e.regions = std::move(regions);
            e.approach = Eigen::Vector3d(1.0, 0.0, 0.0);
            e.yawJitter = 0.3;
            e.rollJitter = PI / 4.0;
            return e;
        }

        ScenarioEndpoint topDownReach(std::vector<ScenarioBox> regions)
        {
            ScenarioEndpoint e;
            e.kind = ScenarioEndpoint::Kind::Reach;
            e.regions = std::move(regions);
            e.approach = Eigen::Vector3d(0.0, 0.0, -1.0);
            e.yawJitter = PI / 2.0;
            e.rollJitter = 0.0;  // about the vertical, roll and yaw are the same turn
            return e;
        }
    }  // namespace

    ScenarioEnvironment makePandaShelf(ScenarioRandom& random, const std::string& frameId)
    {
        ScenarioSceneBuilder builder("panda_shelf", frameId);
        addRobotTable(builder, -0.4, 1.2, -0.8, 0.8);
        const int levels = random.integer(2, 4);
        const double front = random.uniform(0.45, 0.58);
        const double depth = random.uniform(0.30, 0.38);
        const double width = random.uniform(0.70, 1.00);
        const double centerY = random.uniform(-0.15, 0.15);
        const double bottom = random.uniform(0.08, 0.25);
        const double cell = std::min(random.uniform(0.26, 0.34), (1.10 - bottom) / levels);
        const double top = bottom + levels * cell;
        const double y0 = centerY - 0.5 * width;
        const double y1 = centerY + 0.5 * width;
        const double back = front + depth;

        for (int k = 0; k <= levels; ++k)
        {
            const double z = bottom + k * cell;
            builder.addAlignedBox("shelf", {front, y0, z - PLANK}, {back, y1, z});
        }
        builder.addAlignedBox("shelf", {front, y0 - PLANK, 0.0}, {back, y0, top});
        builder.addAlignedBox("shelf", {front, y1, 0.0}, {back, y1 + PLANK, top});
        builder.addAlignedBox("shelf", {back, y0 - PLANK, 0.0}, {back + PLANK, y1 + PLANK, top});
        // Optionally one divider splits every level into two cells.
        const bool divided = random.chance(0.5);
        const double dividerY = centerY + random.uniform(-0.15, 0.15) * width;
        if (divided)
            builder.addAlignedBox("shelf", {front, dividerY - 0.5 * PLANK, bottom},
                                  {back, dividerY + 0.5 * PLANK, top - PLANK});

        std::vector<ScenarioBox> cells;
        for (int k = 0; k < levels; ++k)
        {
            const double floorZ = bottom + k * cell;
            const int objects = random.integer(0, 2);
            for (int i = 0; i < objects; ++i)
            {
                const double radius = random.uniform(0.025, 0.04);
                const double height = random.uniform(0.08, std::min(0.18, cell - 0.06));
                const double x = random.uniform(front + 0.06, back - 0.05);
                const double y = random.uniform(y0 + 0.05, y1 - 0.05);
                builder.addCylinder("object_" + std::to_string(k) + "_" + std::to_string(i), {x, y, floorZ},
                                    height, radius);
            }
            // Hand origin just inside the front face; the fingers reach a further HAND_LENGTH in.
            cells.push_back(box(front + 0.02, front + 0.12, y0 + 0.12, y1 - 0.12, floorZ + 0.06,
                                floorZ + cell - PLANK - 0.07));
        }

        ScenarioEnvironment env;
        env.scenario = "panda_shelf";
        env.robot = ScenarioRobot::Panda;
        env.scene = builder.scene();
        env.goal = forwardReach(cells);
        // Start: either backed out in front of the shelf or inside another cell (pick-and-place between
        // cells).
        std::vector<ScenarioBox> starts = cells;
        starts.push_back(box(0.25, front - 0.15, -0.35, 0.35, 0.25, 0.70));
        env.start = forwardReach(starts);
        env.minimumSeparation = 0.25;
        return env;
    }

    ScenarioEnvironment makePandaBin(ScenarioRandom& random, const std::string& frameId)
    {
        ScenarioSceneBuilder builder("panda_bin", frameId);
        const double side = random.chance(0.5) ? 1.0 : -1.0;
        const double cx = random.uniform(0.45, 0.58);
        const double cy = side * random.uniform(0.10, 0.35);
        const double sx = random.uniform(0.35, 0.50);
        const double sy = random.uniform(0.30, 0.45);
        const double wallHeight = random.uniform(0.18, 0.30);
        const double floorZ = random.uniform(-0.20, 0.05);
        constexpr double WALL = 0.015;
        const double x0 = cx - 0.5 * sx;
        const double x1 = cx + 0.5 * sx;
        const double y0 = cy - 0.5 * sy;
        const double y1 = cy + 0.5 * sy;
        const double rim = floorZ + wallHeight;

        // The robot stands on a pedestal; the bin stands on a low table beside it, below the robot's base.
        builder.addAlignedBox("robot_pedestal", {-0.11, -0.11, -0.6}, {0.11, 0.11, -0.001});
        builder.addAlignedBox("bin_table", {x0 - 0.05, y0 - 0.05, floorZ - WALL - 0.05},
                              {x1 + 0.05, y1 + 0.05, floorZ - WALL});
        builder.addAlignedBox("bin", {x0 - WALL, y0 - WALL, floorZ - WALL}, {x1 + WALL, y1 + WALL, floorZ});
        builder.addAlignedBox("bin", {x0 - WALL, y0 - WALL, floorZ}, {x0, y1 + WALL, rim});
        builder.addAlignedBox("bin", {x1, y0 - WALL, floorZ}, {x1 + WALL, y1 + WALL, rim});
        builder.addAlignedBox("bin", {x0, y0 - WALL, floorZ}, {x1, y0, rim});
        builder.addAlignedBox("bin", {x0, y1, floorZ}, {x1, y1 + WALL, rim});

        const int objects = random.integer(2, 5);
        for (int i = 0; i < objects; ++i)
        {
            const Eigen::Vector3d size(random.uniform(0.04, 0.09), random.uniform(0.04, 0.09),
                                       random.uniform(0.03, 0.07));
            const double x = random.uniform(x0 + 0.05, x1 - 0.05);
            const double y = random.uniform(y0 + 0.05, y1 - 0.05);
            const double yaw = random.uniform(-PI / 2.0, PI / 2.0);
            builder.addBox("part_" + std::to_string(i), {x, y, floorZ + 0.5 * size.z()}, size, yaw);
        }

        // The place tray on the other side of the robot.
        const double tx = random.uniform(0.30, 0.48);
        const double ty = -side * random.uniform(0.30, 0.48);
        const double tz = random.uniform(0.00, 0.20);
        builder.addAlignedBox("tray", {tx - 0.15, ty - 0.12, tz - 0.03}, {tx + 0.15, ty + 0.12, tz});
        builder.addAlignedBox("tray", {tx - 0.03, ty - 0.03, -0.6}, {tx + 0.03, ty + 0.03, tz - 0.03});

        ScenarioEnvironment env;
        env.scenario = "panda_bin";
        env.robot = ScenarioRobot::Panda;
        env.scene = builder.scene();
        env.goal = topDownReach(
            {box(x0 + 0.07, x1 - 0.07, y0 + 0.07, y1 - 0.07, floorZ + HAND_LENGTH + 0.02, rim + 0.02)});
        env.start = topDownReach({box(tx - 0.08, tx + 0.08, ty - 0.06, ty + 0.06, tz + HAND_LENGTH + 0.04,
                                      tz + HAND_LENGTH + 0.25)});
        env.minimumSeparation = 0.25;
        return env;
    }

    ScenarioEnvironment makePandaCage(ScenarioRandom& random, const std::string& frameId)
    {
        ScenarioSceneBuilder builder("panda_cage", frameId);
        addRobotTable(builder, -0.4, 1.0, -0.7, 0.7);
        const double cx = random.uniform(0.50, 0.62);
        const double cy = random.uniform(-0.25, 0.25);
        const double sx = random.uniform(0.30, 0.38);
        const double sy = random.uniform(0.36, 0.46);
        const double sz = random.uniform(0.30, 0.38);
        const double floorZ = random.uniform(0.15, 0.35);
        const double x0 = cx - 0.5 * sx;
        const double x1 = cx + 0.5 * sx;
        const double y0 = cy - 0.5 * sy;
        const double y1 = cy + 0.5 * sy;
        const double z0 = floorZ;
        const double z1 = floorZ + sz;

        builder.addAlignedBox("cage_stand", {cx - 0.05, cy - 0.05, 0.0}, {cx + 0.05, cy + 0.05, z0 - PLANK});
        builder.addAlignedBox("cage", {x0 - PLANK, y0 - PLANK, z0 - PLANK}, {x1 + PLANK, y1 + PLANK, z0});
        builder.addAlignedBox("cage", {x0 - PLANK, y0 - PLANK, z1}, {x1 + PLANK, y1 + PLANK, z1 + PLANK});
        builder.addAlignedBox("cage", {x1, y0 - PLANK, z0}, {x1 + PLANK, y1 + PLANK, z1});
        builder.addAlignedBox("cage", {x0 - PLANK, y0 - PLANK, z0}, {x1, y0, z1});
        builder.addAlignedBox("cage", {x0 - PLANK, y1, z0}, {x1, y1 + PLANK, z1});
        // Front wall (facing the robot) with one window. The hand is 0.2 m across its fingers and 0.22 m with
        // the benchmark's 1 cm padding; the wrist behind it is about 0.15 m across. A window of 0.28-0.34 by
        // 0.22-0.28 m leaves the hand 3-6 cm to either side: a narrow passage, but a real one (the 0.22-0.28
        // by 0.19-0.24 m of the first sets was barely wider than the padded hand; docs/scenarios.md).
        const double windowWidth = random.uniform(0.28, std::min(0.34, sy - 0.04));
        const double windowHeight = random.uniform(0.22, std::min(0.28, sz - 0.04));
        const double wy = random.uniform(y0 + 0.5 * windowWidth + 0.02, y1 - 0.5 * windowWidth - 0.02);
        const double wz = random.uniform(z0 + 0.5 * windowHeight + 0.02, z1 - 0.5 * windowHeight - 0.02);
        const double wy0 = wy - 0.5 * windowWidth;
        const double wy1 = wy + 0.5 * windowWidth;
        const double wz0 = wz - 0.5 * windowHeight;
        const double wz1 = wz + 0.5 * windowHeight;
        builder.addAlignedBox("cage", {x0 - PLANK, y0, z0}, {x0, wy0, z1});
        builder.addAlignedBox("cage", {x0 - PLANK, wy1, z0}, {x0, y1, z1});
        builder.addAlignedBox("cage", {x0 - PLANK, wy0, z0}, {x0, wy1, wz0});
        builder.addAlignedBox("cage", {x0 - PLANK, wy0, wz1}, {x0, wy1, z1});

        ScenarioEnvironment env;
        env.scenario = "panda_cage";
        env.robot = ScenarioRobot::Panda;
        env.scene = builder.scene();
        // Hand inside, its fingers short of the back wall.
        env.goal = forwardReach(
            {box(x0 + 0.03, x1 - HAND_LENGTH - 0.03, wy0 + 0.05, wy1 - 0.05, wz0 + 0.04, wz1 - 0.04)});
        env.goal.yawJitter = 0.2;
        env.goal.rollJitter = 0.3;
        // Start outside, above the cage (the hand must come down, turn and enter through the window).
        env.start = topDownReach(
            {box(x0, x1, y0, y1, z1 + PLANK + HAND_LENGTH + 0.05, z1 + PLANK + HAND_LENGTH + 0.25)});
        env.minimumSeparation = 0.2;
        return env;
    }
}  // namespace ompl_mgs
