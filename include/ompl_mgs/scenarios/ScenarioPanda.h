#pragma once
// The three Panda (7-DOF) environments of the paper (Fig. 2, left): shelf pick-and-place, bin picking and
// cage extraction. The robot's base link is the planning frame, at the origin, the floor at z = 0, the robot
// facing +x. Every call draws a new instance from random; dimensions and randomisation are in
// docs/scenarios.md.

#include <ompl_mgs/scenarios/ScenarioEnvironment.h>

#include <string>

namespace ompl_mgs
{
    /// A shelf of 2-4 levels in front of the robot with objects on the boards; the goal reaches into a cell.
    ScenarioEnvironment makePandaShelf(ScenarioRandom& random, const std::string& frameId);
    /// A walled bin beside and below the robot with objects in it; the goal picks top-down inside the bin,
    /// the start is above a tray on the other side.
    ScenarioEnvironment makePandaBin(ScenarioRandom& random, const std::string& frameId);
    /// A closed cage with one window in its front wall; the goal reaches into the cage through the window.
    ScenarioEnvironment makePandaCage(ScenarioRandom& random, const std::string& frameId);
}  // namespace ompl_mgs
