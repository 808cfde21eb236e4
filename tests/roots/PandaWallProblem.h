#pragma once
// A Panda with a small wall between the end effector's start and goal positions.

#include <fcl/geometry/shape/box.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl_mgs/robot/GroupStateSpace.h>
#include <ompl_mgs/scene/CollisionWorld.h>
#include <ompl_mgs/scene/RobotValidityChecker.h>

#include <memory>
#include <vector>

#include "RootsTestRobots.h"

namespace roots_test
{
    struct PandaProblem
    {
        std::shared_ptr<const ompl_mgs::RobotModel> model;
        ompl_mgs::PlanningGroup group;
        std::shared_ptr<const ompl_mgs::CollisionWorld> world;
        ompl::base::SpaceInformationPtr si;
        std::shared_ptr<ompl_mgs::RobotValidityChecker> checker;
        std::vector<double> startPositions;
        std::unique_ptr<ompl::base::ScopedState<>> start, goal;
    };

    /// withWall: a 0.3 x 0.02 x 0.4 m box at (0.45, 0, 0.45), between the two arm poses (joint 1 at -0.9 and
    /// +0.9 rad, hand at about y = -0.4 and +0.4).
    inline PandaProblem pandaWallProblem(bool withWall)
    {
        PandaProblem p;
        p.model = panda();
        p.group = p.model->group("panda_arm");
        std::vector<ompl_mgs::CollisionWorld::Body> bodies;
        if (withWall)
        {
            ompl_mgs::CollisionWorld::Body wall;
            wall.objectId = "wall";
            wall.description = "box";
            wall.geometry = std::make_shared<fcl::Boxd>(0.3, 0.02, 0.4);
            wall.pose.translation() = Eigen::Vector3d(0.45, 0.0, 0.45);
            bodies.push_back(wall);
        }
        p.world = std::make_shared<ompl_mgs::CollisionWorld>(std::move(bodies));
        auto space = ompl_mgs::makeGroupStateSpace(*p.model, p.group);
        p.si = std::make_shared<ompl::base::SpaceInformation>(space);
        p.startPositions = p.model->defaultPositions();
        p.checker = std::make_shared<ompl_mgs::RobotValidityChecker>(p.si, p.model, p.group, p.world,
                                                                     p.startPositions);
        p.si->setStateValidityChecker(p.checker);
        p.si->setStateValidityCheckingResolution(0.005);
        p.si->setup();
        p.start = std::make_unique<ompl::base::ScopedState<>>(space);
        p.goal = std::make_unique<ompl::base::ScopedState<>>(space);
        const std::vector<double> s{-0.9, 0.3, 0.0, -2.0, 0.0, 2.3, 0.785};
        const std::vector<double> g{0.9, 0.3, 0.0, -2.0, 0.0, 2.3, 0.785};
        space->copyFromReals(p.start->get(), s);
        space->copyFromReals(p.goal->get(), g);
        return p;
    }
}  // namespace roots_test
