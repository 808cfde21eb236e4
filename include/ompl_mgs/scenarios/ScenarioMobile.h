#pragma once
// The four Ridgeback + UR10e (9-DOF) environments of the paper (Fig. 2, right): low-clearance passage, deep
// shelf reach, cluttered table and combined warehouse, plus the room-with-furniture map of the x-y-theta
// navigation domain (the "base" group). The world frame is the planning frame, the floor at z = 0, the base
// free to move in x, y and heading. Dimensions and randomisation are in docs/scenarios.md.

#include <ompl_mgs/scenarios/ScenarioEnvironment.h>

#include <string>

namespace ompl_mgs
{
    /// Footprint and tucked-arm height the mobile environments are sized for (Ridgeback + UR10e as shipped in
    /// robots/ridgeback_ur10e); tests check the tucked robot fits under the lowest beam drawn.
    struct MobileRobotEnvelope
    {
        static constexpr double HALF_LENGTH = 0.48;  ///< base, along its heading
        static constexpr double HALF_WIDTH = 0.40;
        static constexpr double TUCKED_HEIGHT = 1.16;  ///< highest point of the robot with the arm tucked
    };

    /// Two rooms joined by a short tunnel under a low beam: the start is tucked on one side, the goal reaches
    /// over a table on the other side.
    ScenarioEnvironment makeMobilePassage(ScenarioRandom& random, const std::string& frameId);
    /// A deep shelf (0.6-0.8 m) away from the start: the base must drive up and the arm reach in.
    ScenarioEnvironment makeMobileDeepShelf(ScenarioRandom& random, const std::string& frameId);
    /// A table with clutter: start and goal reach over opposite sides, so the base moves around it.
    ScenarioEnvironment makeMobileTable(ScenarioRandom& random, const std::string& frameId);
    /// Two shelf rows forming an aisle and a table at its end; reaches between shelves and the table.
    ScenarioEnvironment makeMobileWarehouse(ScenarioRandom& random, const std::string& frameId);
    /// A room divided by walls with doors, shelves along the walls and tables; start and goal are tucked base
    /// poses in different parts of the room.
    ScenarioEnvironment makeNavigationRoom(ScenarioRandom& random, const std::string& frameId);
}  // namespace ompl_mgs
