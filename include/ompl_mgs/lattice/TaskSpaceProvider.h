#pragma once
// The small interface through which a robot model (or a user) gives the end-effector position of a state.
// The lattice uses it for the task-space adaptive-primitive rule, the search core for task-space heuristics.

#include <ompl/base/State.h>

namespace ompl_mgs
{
    class TaskSpaceProvider
    {
      public:
        virtual ~TaskSpaceProvider() = default;
        /// Writes the end-effector position of state (metres) to xyz. Called from hot paths: do not allocate.
        virtual void endEffectorPosition(const ompl::base::State* state, double xyz[3]) const = 0;
    };
}  // namespace ompl_mgs
