// Test stand-in for OMPL 1.7's ompl/geometric/PathSimplifier.h (used by tests/programs/ompl17_api.sh only):
// the public and protected interface of ompl::geometric::PathSimplifier as ompl/ompl declares it after
// ompl#1120 (read at commit 2db81e2154cad93f4b823b2afcd3e7c021ea2b2f), on this machine's other OMPL headers.
// What changed from 1.5: shortcutPath is now partialShortcutPath, ropeShortcutPath and perturbPath are new,
// the constructor takes an optional optimization objective (member obj_), simplify() and simplifyMax()
// return whether the result is valid.
#ifndef OMPL_GEOMETRIC_PATH_SIMPLIFIER_
#define OMPL_GEOMETRIC_PATH_SIMPLIFIER_

#include <limits>
#include <memory>
#include <vector>

#include "ompl/base/OptimizationObjective.h"
#include "ompl/base/PlannerTerminationCondition.h"
#include "ompl/base/SpaceInformation.h"
#include "ompl/base/goals/GoalSampleableRegion.h"
#include "ompl/geometric/PathGeometric.h"
#include "ompl/util/ClassForward.h"
#include "ompl/util/RandomNumbers.h"

namespace ompl
{
    namespace geometric
    {
        OMPL_CLASS_FORWARD(PathSimplifier);

        class PathSimplifier
        {
          public:
            PathSimplifier(base::SpaceInformationPtr si, const base::GoalPtr& goal = ompl::base::GoalPtr(),
                           const base::OptimizationObjectivePtr& obj = nullptr);
            virtual ~PathSimplifier() = default;

            bool reduceVertices(PathGeometric& path, unsigned int maxSteps = 0,
                                unsigned int maxEmptySteps = 0, double rangeRatio = 0.33);
            bool ropeShortcutPath(PathGeometric& path, double delta = 1.0, double equivalenceTolerance = 0.1);
            bool partialShortcutPath(PathGeometric& path, unsigned int maxSteps = 0,
                                     unsigned int maxEmptySteps = 0, double rangeRatio = 0.33,
                                     double snapToVertex = 0.005);
            bool perturbPath(PathGeometric& path, double stepSize, unsigned int maxSteps = 0,
                             unsigned int maxEmptySteps = 0, double snapToVertex = 0.005);
            bool collapseCloseVertices(PathGeometric& path, unsigned int maxSteps = 0,
                                       unsigned int maxEmptySteps = 0);
            void smoothBSpline(PathGeometric& path, unsigned int maxSteps = 5,
                               double minChange = std::numeric_limits<double>::epsilon());
            bool simplifyMax(PathGeometric& path);
            bool simplify(PathGeometric& path, double maxTime, bool atLeastOnce = true);
            bool simplify(PathGeometric& path, const base::PlannerTerminationCondition& ptc,
                          bool atLeastOnce = true);
            bool findBetterGoal(PathGeometric& path, double maxTime, unsigned int samplingAttempts = 10,
                                double rangeRatio = 0.33, double snapToVertex = 0.005);
            bool findBetterGoal(PathGeometric& path, const base::PlannerTerminationCondition& ptc,
                                unsigned int samplingAttempts = 10, double rangeRatio = 0.33,
                                double snapToVertex = 0.005);
            void freeStates(bool flag);
            bool freeStates() const;

          protected:
            int selectAlongPath(std::vector<double> dists, std::vector<base::State*> states, double distTo,
                                double threshold, base::State* select_state, int& pos);

            base::SpaceInformationPtr si_;
            std::shared_ptr<base::GoalSampleableRegion> gsr_;
            base::OptimizationObjectivePtr obj_;
            bool freeStates_;
            RNG rng_;
        };
    }  // namespace geometric
}  // namespace ompl

#endif
