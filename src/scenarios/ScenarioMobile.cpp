#include <ompl_mgs/scenarios/ScenarioMobile.h>
#include <ompl_mgs/scenarios/ScenarioSceneBuilder.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace ompl_mgs
{
    namespace
    {
        constexpr double PI = 3.14159265358979323846;
        constexpr double PLANK = 0.03;
        constexpr double WALL_HEIGHT = 2.0;
        /// Reach regions are kept this far from boards and walls (the tool and wrist are about 0.1 m thick).
        constexpr double TOOL_MARGIN = 0.10;
        /// Where the base may stand: half the diagonal of the footprint plus a margin, from any obstacle.
        constexpr double BASE_CLEARANCE = 0.70;

        ScenarioBox box(double x0, double x1, double y0, double y1, double z0, double z1)
        {
            ScenarioBox b;
            b.lower = Eigen::Vector3d(x0, y0, z0);
            b.upper = Eigen::Vector3d(x1, y1, z1);
            return b;
        }

        ScenarioEndpoint reach(std::vector<ScenarioBox> regions, const Eigen::Vector3d& approach,
                               const Eigen::Vector2d& baseDirection, double standoffMin, double standoffMax)
        {
            ScenarioEndpoint e;
            e.kind = ScenarioEndpoint::Kind::Reach;
            e.regions = std::move(regions);
            e.approach = approach;
            e.yawJitter = approach.z() < -0.5 ? PI / 2.0 : 0.25;
            e.rollJitter = approach.z() < -0.5 ? 0.0 : PI / 4.0;
            e.baseDirection = baseDirection;
            e.standoffMin = standoffMin;
            e.standoffMax = standoffMax;
            e.lateral = 0.25;
            return e;
        }

        ScenarioEndpoint tucked(std::vector<ScenarioBox> regions)
        {
            ScenarioEndpoint e;
            e.kind = ScenarioEndpoint::Kind::Tucked;
            e.regions = std::move(regions);
            e.baseYaw = 0.0;
            e.baseYawJitter = PI;
            return e;
        }

        /// A table: a top of thickness 0.04 on four legs.
        void addTable(ScenarioSceneBuilder& builder, const std::string& id, double cx, double cy, double sx,
                      double sy, double height)
        {
            builder.addAlignedBox(id, {cx - 0.5 * sx, cy - 0.5 * sy, height - 0.04},
                                  {cx + 0.5 * sx, cy + 0.5 * sy, height});
            for (int i = 0; i < 4; ++i)
            {
                const double lx = cx + ((i & 1) ? 1.0 : -1.0) * (0.5 * sx - 0.05);
                const double ly = cy + ((i & 2) ? 1.0 : -1.0) * (0.5 * sy - 0.05);
                builder.addAlignedBox(id, {lx - 0.025, ly - 0.025, 0.0},
                                      {lx + 0.025, ly + 0.025, height - 0.04});
            }
        }

        /// A shelf unit open towards -x (facing a robot at smaller x) in its own frame, then placed by a turn
        /// of quarterTurns * 90 degrees about z and a shift; returns the reach region of each cell (world
        /// frame).
        struct ShelfSpec
        {
            double depth, width, bottom, cell;
            int levels;
            int uprights;  ///< vertical dividers inside the unit
            double objectsPerCell;
        };

        std::vector<ScenarioBox> addShelf(ScenarioSceneBuilder& builder, ScenarioRandom& random,
                                          const std::string& id, const ShelfSpec& s,
                                          const Eigen::Vector2d& frontCenter, int quarterTurns,
                                          double reachDepthMin, double reachDepthMax)
        {
            // Local frame: x from the open front (0) to the back (depth), y across, z up.
            auto place = [&](const Eigen::Vector3d& p) -> Eigen::Vector3d
            {
                switch (((quarterTurns % 4) + 4) % 4)
                {
                    case 1:
                        return {frontCenter.x() - p.y(), frontCenter.y() + p.x(), p.z()};
                    case 2:
                        return {frontCenter.x() - p.x(), frontCenter.y() - p.y(), p.z()};
                    case 3:
                        return {frontCenter.x() + p.y(), frontCenter.y() - p.x(), p.z()};
                    default:
                        return {frontCenter.x() + p.x(), frontCenter.y() + p.y(), p.z()};
                }
            };
            auto addLocalBox =
                [&](const std::string& name, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi)
            {
                const Eigen::Vector3d a = place(lo);
                const Eigen::Vector3d b = place(hi);
                builder.addAlignedBox(name, a.cwiseMin(b), a.cwiseMax(b));
            };
            auto localRegion = [&](const Eigen::Vector3d& lo, const Eigen::Vector3d& hi)
            {
                const Eigen::Vector3d a = place(lo);
                const Eigen::Vector3d b = place(hi);
                ScenarioBox r;
                r.lower = a.cwiseMin(b);
                r.upper = a.cwiseMax(b);
                return r;
            };

            const double hw = 0.5 * s.width;
            const double top = s.bottom + s.levels * s.cell;
            for (int k = 0; k <= s.levels; ++k)
            {
                const double z = s.bottom + k * s.cell;
                addLocalBox(id, {0.0, -hw, z - PLANK}, {s.depth, hw, z});
            }
            addLocalBox(id, {0.0, -hw - PLANK, 0.0}, {s.depth, -hw, top});
            addLocalBox(id, {0.0, hw, 0.0}, {s.depth, hw + PLANK, top});
            addLocalBox(id, {s.depth, -hw - PLANK, 0.0}, {s.depth + PLANK, hw + PLANK, top});
            std::vector<double> walls{-hw};
            for (int u = 1; u <= s.uprights; ++u)
            {
                const double y = -hw + s.width * u / (s.uprights + 1);
                addLocalBox(id, {0.0, y - 0.5 * PLANK, s.bottom}, {s.depth, y + 0.5 * PLANK, top - PLANK});
                walls.push_back(y);
            }
            walls.push_back(hw);

            std::vector<ScenarioBox> cells;
            int objectCount = 0;
            for (int k = 0; k < s.levels; ++k)
            {
                const double floorZ = s.bottom + k * s.cell;
                for (std::size_t c = 0; c + 1 < walls.size(); ++c)
                {
                    const double c0 = walls[c] + 0.5 * PLANK;
                    const double c1 = walls[c + 1] - 0.5 * PLANK;
                    const int objects = random.chance(s.objectsPerCell - std::floor(s.objectsPerCell))
                                            ? static_cast<int>(s.objectsPerCell) + 1
                                            : static_cast<int>(s.objectsPerCell);
                    for (int i = 0; i < objects; ++i)
                    {
                        const Eigen::Vector3d size(random.uniform(0.08, 0.2), random.uniform(0.08, 0.2),
                                                   random.uniform(0.08, std::min(0.25, s.cell - 0.12)));
                        const double x = random.uniform(reachDepthMax + 0.05, s.depth - 0.5 * size.x());
                        const double y = random.uniform(c0 + 0.5 * size.y(), c1 - 0.5 * size.y());
                        if (x - 0.5 * size.x() < 0.0 || !(c1 - c0 > size.y()))
                            continue;
                        addLocalBox(id + "_item_" + std::to_string(objectCount++),
                                    {x - 0.5 * size.x(), y - 0.5 * size.y(), floorZ},
                                    {x + 0.5 * size.x(), y + 0.5 * size.y(), floorZ + size.z()});
                    }
                    if (c1 - c0 > 2.0 * TOOL_MARGIN + 0.05)
                        cells.push_back(localRegion(
                            {reachDepthMin, c0 + TOOL_MARGIN, floorZ + TOOL_MARGIN},
                            {reachDepthMax, c1 - TOOL_MARGIN, floorZ + s.cell - PLANK - TOOL_MARGIN}));
                }
            }
            return cells;
        }

        Eigen::Vector3d horizontal(int quarterTurns)
        {
            const std::array<Eigen::Vector3d, 4> d{Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0),
                                                   Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(0, -1, 0)};
            return d[static_cast<std::size_t>(((quarterTurns % 4) + 4) % 4)];
        }
    }  // namespace

    ScenarioEnvironment makeMobilePassage(ScenarioRandom& random, const std::string& frameId)
    {
        ScenarioSceneBuilder builder("mm_passage", frameId);
        const double wallX = random.uniform(-0.3, 0.3);
        const double thickness = random.uniform(0.3, 0.8);
        const double gapWidth = random.uniform(1.05, 1.30);
        const double gapY = random.uniform(-1.0, 1.0);
        const double beamZ = MobileRobotEnvelope::TUCKED_HEIGHT + random.uniform(0.08, 0.25);
        const double wx0 = wallX - 0.5 * thickness;
        const double wx1 = wallX + 0.5 * thickness;
        const double g0 = gapY - 0.5 * gapWidth;
        const double g1 = gapY + 0.5 * gapWidth;
        // The wall runs past the base's y limits (+-5 m), so the tunnel is the only way through.
        builder.addAlignedBox("wall", {wx0, -5.6, 0.0}, {wx1, g0, WALL_HEIGHT});
        builder.addAlignedBox("wall", {wx0, g1, 0.0}, {wx1, 5.6, WALL_HEIGHT});
        builder.addAlignedBox("beam", {wx0, g0, beamZ}, {wx1, g1, WALL_HEIGHT});

        const double tableX = wx1 + random.uniform(1.6, 2.2);
        const double tableY = random.uniform(-1.2, 1.2);
        const double tableHeight = random.uniform(0.70, 0.80);
        addTable(builder, "table", tableX, tableY, 0.6, 0.8, tableHeight);
        const int items = random.integer(1, 3);
        for (int i = 0; i < items; ++i)
        {
            const double r = random.uniform(0.03, 0.05);
            builder.addCylinder(
                "table_item_" + std::to_string(i),
                {tableX + random.uniform(-0.22, 0.22), tableY + random.uniform(-0.32, 0.32), tableHeight},
                random.uniform(0.08, 0.2), r);
        }

        ScenarioEnvironment env;
        env.scenario = "mm_passage";
        env.robot = ScenarioRobot::RidgebackUr10e;
        env.scene = builder.scene();
        env.start = tucked({box(wx0 - 2.6, wx0 - BASE_CLEARANCE - 0.3, -1.6, 1.6, 0.0, 0.0)});
        env.goal = reach({box(tableX - 0.2, tableX + 0.2, tableY - 0.3, tableY + 0.3, tableHeight + 0.12,
                              tableHeight + 0.35)},
                         Eigen::Vector3d(0, 0, -1), Eigen::Vector2d(-1.0, 0.0), 0.75, 1.05);
        env.minimumSeparation = 1.0;
        return env;
    }

    ScenarioEnvironment makeMobileDeepShelf(ScenarioRandom& random, const std::string& frameId)
    {
        ScenarioSceneBuilder builder("mm_deep_shelf", frameId);
        ShelfSpec s;
        s.depth = random.uniform(0.60, 0.80);
        s.width = random.uniform(1.2, 1.8);
        s.levels = random.integer(2, 3);
        s.bottom = random.uniform(0.35, 0.60);
        s.cell = random.uniform(0.38, 0.46);
        s.uprights = random.integer(0, 1);
        s.objectsPerCell = 0.5;
        const double front = random.uniform(1.6, 2.4);
        const double centerY = random.uniform(-1.0, 1.0);
        // Deep reach: the tool origin from 0.3 m into the shelf to near its back.
        const std::vector<ScenarioBox> cells =
            addShelf(builder, random, "shelf", s, {front, centerY}, 0, 0.30, s.depth - 0.18);

        ScenarioEnvironment env;
        env.scenario = "mm_deep_shelf";
        env.robot = ScenarioRobot::RidgebackUr10e;
        env.scene = builder.scene();
        env.start = tucked({box(-1.6, front - 1.5, -1.6, 1.6, 0.0, 0.0)});
        env.goal = reach(cells, horizontal(0), Eigen::Vector2d(-1.0, 0.0), 0.95, 1.35);
        env.minimumSeparation = 1.0;
        return env;
    }

    ScenarioEnvironment makeMobileTable(ScenarioRandom& random, const std::string& frameId)
    {
        ScenarioSceneBuilder builder("mm_table", frameId);
        const double cx = random.uniform(-0.3, 0.3);
        const double cy = random.uniform(-0.3, 0.3);
        const double sx = random.uniform(1.2, 1.8);
        const double sy = random.uniform(0.7, 1.0);
        const double height = random.uniform(0.70, 0.80);
        addTable(builder, "table", cx, cy, sx, sy, height);
        const int clutter = random.integer(5, 10);
        for (int i = 0; i < clutter; ++i)
        {
            const double x = random.uniform(cx - 0.5 * sx + 0.08, cx + 0.5 * sx - 0.08);
            const double y = random.uniform(cy - 0.5 * sy + 0.08, cy + 0.5 * sy - 0.08);
            if (random.chance(0.5))
                builder.addCylinder("clutter_" + std::to_string(i), {x, y, height},
                                    random.uniform(0.06, 0.25), random.uniform(0.025, 0.05));
            else
            {
                const Eigen::Vector3d size(random.uniform(0.05, 0.12), random.uniform(0.05, 0.12),
                                           random.uniform(0.05, 0.2));
                builder.addBox("clutter_" + std::to_string(i), {x, y, height + 0.5 * size.z()}, size,
                               random.uniform(-PI / 2.0, PI / 2.0));
            }
        }

        // Start and goal reach over opposite sides of the table: a band 0.05-0.35 m in from that edge.
        const int startSide = random.integer(0, 3);
        auto sideEndpoint = [&](int side)
        {
            const Eigen::Vector3d out = horizontal(side);
            ScenarioBox r = box(cx - 0.5 * sx + 0.08, cx + 0.5 * sx - 0.08, cy - 0.5 * sy + 0.08,
                                cy + 0.5 * sy - 0.08, height + 0.12, height + 0.35);
            if (out.x() > 0.5)
                r.lower.x() = cx + 0.5 * sx - 0.35;
            else if (out.x() < -0.5)
                r.upper.x() = cx - 0.5 * sx + 0.35;
            else if (out.y() > 0.5)
                r.lower.y() = cy + 0.5 * sy - 0.35;
            else
                r.upper.y() = cy - 0.5 * sy + 0.35;
            return reach({r}, Eigen::Vector3d(0, 0, -1), out.head<2>(), 0.75, 1.05);
        };

        ScenarioEnvironment env;
        env.scenario = "mm_table";
        env.robot = ScenarioRobot::RidgebackUr10e;
        env.scene = builder.scene();
        env.start = sideEndpoint(startSide);
        env.goal = sideEndpoint(startSide + 2);
        env.minimumSeparation = 0.5;
        return env;
    }

    ScenarioEnvironment makeMobileWarehouse(ScenarioRandom& random, const std::string& frameId)
    {
        ScenarioSceneBuilder builder("mm_warehouse", frameId);
        const double aisle = random.uniform(1.7, 2.1);
        const double rowStart = random.uniform(-2.0, -1.5);
        const double rowLength = random.uniform(2.6, 3.4);
        ShelfSpec s;
        s.depth = random.uniform(0.45, 0.60);
        s.width = rowLength;
        s.levels = 3;
        s.bottom = random.uniform(0.25, 0.40);
        s.cell = random.uniform(0.38, 0.44);
        s.uprights = 2;
        s.objectsPerCell = 0.7;
        const double rowCenterX = rowStart + 0.5 * rowLength;
        // Row A on the +y side opens towards -y (its depth along +y: one quarter turn), row B mirrors it.
        const std::vector<ScenarioBox> rowA =
            addShelf(builder, random, "shelf_a", s, {rowCenterX, 0.5 * aisle}, 1, 0.05, 0.22);
        const std::vector<ScenarioBox> rowB =
            addShelf(builder, random, "shelf_b", s, {rowCenterX, -0.5 * aisle}, 3, 0.05, 0.22);
        const double tableX = rowStart + rowLength + random.uniform(1.2, 1.6);
        const double tableY = random.uniform(-0.4, 0.4);
        const double tableHeight = random.uniform(0.70, 0.80);
        addTable(builder, "table", tableX, tableY, 0.8, 0.8, tableHeight);
        builder.addAlignedBox("back_wall", {tableX + 1.6, -3.0, 0.0}, {tableX + 1.8, 3.0, WALL_HEIGHT});

        const ScenarioEndpoint shelfA =
            reach(rowA, Eigen::Vector3d(0, 1, 0), Eigen::Vector2d(0, -1), 0.75, 1.0);
        const ScenarioEndpoint shelfB =
            reach(rowB, Eigen::Vector3d(0, -1, 0), Eigen::Vector2d(0, 1), 0.75, 1.0);
        const ScenarioEndpoint table = reach({box(tableX - 0.3, tableX + 0.3, tableY - 0.3, tableY + 0.3,
                                                  tableHeight + 0.12, tableHeight + 0.35)},
                                             Eigen::Vector3d(0, 0, -1), Eigen::Vector2d(-1, 0), 0.8, 1.1);
        // Pick from one row, place on the table or into the other row.
        const bool fromA = random.chance(0.5);
        ScenarioEnvironment env;
        env.scenario = "mm_warehouse";
        env.robot = ScenarioRobot::RidgebackUr10e;
        env.scene = builder.scene();
        env.start = fromA ? shelfA : shelfB;
        env.goal = random.chance(0.5) ? table : (fromA ? shelfB : shelfA);
        env.minimumSeparation = 1.0;
        return env;
    }

    ScenarioEnvironment makeNavigationRoom(ScenarioRandom& random, const std::string& frameId)
    {
        ScenarioSceneBuilder builder("nav_xytheta", frameId);
        const double halfX = 0.5 * random.uniform(7.0, 8.0);
        const double halfY = 0.5 * random.uniform(5.0, 6.0);
        constexpr double T = 0.1;
        constexpr double H = 1.5;
        builder.addAlignedBox("walls", {-halfX - T, -halfY - T, 0.0}, {halfX + T, -halfY, H});
        builder.addAlignedBox("walls", {-halfX - T, halfY, 0.0}, {halfX + T, halfY + T, H});
        builder.addAlignedBox("walls", {-halfX - T, -halfY, 0.0}, {-halfX, halfY, H});
        builder.addAlignedBox("walls", {halfX, -halfY, 0.0}, {halfX + T, halfY, H});

        // A wall across x splits the room; the right half is split again along y. Each has one door.
        const double splitX = random.uniform(-0.8, 0.8);
        const double splitY = random.uniform(-0.4, 0.4);
        // The door of the first wall opens into one of the two right-hand rooms, clear of the second wall.
        const double doorWidth1 = random.uniform(1.1, 1.4);
        const bool upperDoor = random.chance(0.5);
        const double door1 =
            upperDoor ? random.uniform(splitY + 0.4 + 0.5 * doorWidth1, halfY - 0.3 - 0.5 * doorWidth1)
                      : random.uniform(-halfY + 0.3 + 0.5 * doorWidth1, splitY - 0.4 - 0.5 * doorWidth1);
        builder.addAlignedBox("walls", {splitX - 0.5 * T, -halfY, 0.0},
                              {splitX + 0.5 * T, door1 - 0.5 * doorWidth1, H});
        builder.addAlignedBox("walls", {splitX - 0.5 * T, door1 + 0.5 * doorWidth1, 0.0},
                              {splitX + 0.5 * T, halfY, H});
        const double door2 = random.uniform(splitX + 1.0, halfX - 1.0);
        const double doorWidth2 = random.uniform(1.1, 1.4);
        builder.addAlignedBox("walls", {splitX + 0.5 * T, splitY - 0.5 * T, 0.0},
                              {door2 - 0.5 * doorWidth2, splitY + 0.5 * T, H});
        builder.addAlignedBox("walls", {door2 + 0.5 * doorWidth2, splitY - 0.5 * T, 0.0},
                              {halfX, splitY + 0.5 * T, H});

        // Furniture stays 1.3 m clear of the doors so every room stays reachable.
        const std::array<Eigen::Vector2d, 2> doors{Eigen::Vector2d(splitX, door1),
                                                   Eigen::Vector2d(door2, splitY)};
        auto clearOfDoors = [&](double x0, double x1, double y0, double y1)
        {
            for (const Eigen::Vector2d& d : doors)
            {
                const double dx = std::max({x0 - d.x(), 0.0, d.x() - x1});
                const double dy = std::max({y0 - d.y(), 0.0, d.y() - y1});
                if (dx * dx + dy * dy < 1.3 * 1.3)
                    return false;
            }
            return true;
        };
        int furniture = 0;
        // Shelves along the outer walls (y = +-halfY).
        for (int i = 0; i < 4; ++i)
        {
            const double length = random.uniform(1.0, 1.6);
            const double depth = random.uniform(0.35, 0.5);
            const double x = random.uniform(-halfX + 0.1 + 0.5 * length, halfX - 0.1 - 0.5 * length);
            const bool north = (i % 2) == 0;
            const double y0 = north ? halfY - depth : -halfY;
            const double y1 = north ? halfY : -halfY + depth;
            if (std::fabs(x - splitX) < 0.5 * length + 0.1 ||
                !clearOfDoors(x - 0.5 * length, x + 0.5 * length, y0, y1))
                continue;
            builder.addAlignedBox("shelf_" + std::to_string(furniture++), {x - 0.5 * length, y0, 0.0},
                                  {x + 0.5 * length, y1, 1.8});
        }
        // Tables inside the rooms.
        for (int i = 0; i < 3; ++i)
        {
            const double sx = random.uniform(0.8, 1.4);
            const double sy = random.uniform(0.6, 0.9);
            const double x = random.uniform(-halfX + 0.9, halfX - 0.9);
            const double y = random.uniform(-halfY + 0.9, halfY - 0.9);
            const double x0 = x - 0.5 * sx, x1 = x + 0.5 * sx, y0 = y - 0.5 * sy, y1 = y + 0.5 * sy;
            const bool crossesWall = (x0 < splitX + 0.9 && x1 > splitX - 0.9) ||
                                     (x1 > splitX && y0 < splitY + 0.9 && y1 > splitY - 0.9);
            if (crossesWall || !clearOfDoors(x0, x1, y0, y1))
                continue;
            builder.addAlignedBox("table_" + std::to_string(furniture++), {x0, y0, 0.0}, {x1, y1, 0.75});
        }

        // The three rooms; start and goal in two different ones.
        const double m = 0.55;
        const std::array<ScenarioBox, 3> rooms{box(-halfX + m, splitX - m, -halfY + m, halfY - m, 0, 0),
                                               box(splitX + m, halfX - m, splitY + m, halfY - m, 0, 0),
                                               box(splitX + m, halfX - m, -halfY + m, splitY - m, 0, 0)};
        const int startRoom = random.integer(0, 2);
        const int goalRoom = (startRoom + random.integer(1, 2)) % 3;

        ScenarioEnvironment env;
        env.scenario = "nav_xytheta";
        env.robot = ScenarioRobot::RidgebackUr10e;
        env.scene = builder.scene();
        env.start = tucked({rooms[static_cast<std::size_t>(startRoom)]});
        env.goal = tucked({rooms[static_cast<std::size_t>(goalRoom)]});
        env.minimumSeparation = 1.5;
        return env;
    }
}  // namespace ompl_mgs
