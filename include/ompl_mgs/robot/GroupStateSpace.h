#pragma once
// The OMPL state space of a planning group and the mapping between its states and full robot positions.

#include <ompl/base/StateSpace.h>
#include <ompl_mgs/robot/RobotModel.h>

#include <memory>
#include <vector>

namespace ompl_mgs
{
    /// The OMPL state space of a planning group: variables in group order; bounded variables as RealVector,
    /// continuous joints (and planar theta) as SO2 subspaces, so that copyToReals/copyFromReals give group
    /// variable order. A group whose variables are all bounded gives a plain RealVectorStateSpace.
    /// Consecutive bounded variables share one RealVector subspace. Throws InputError for floating joints and
    /// for bounded variables without finite limits.
    ompl::base::StateSpacePtr makeGroupStateSpace(const RobotModel& model, const PlanningGroup& group);

    /// Copies between states of makeGroupStateSpace(model, group) and full robot position vectors.
    class GroupStateMapping
    {
      public:
        /// fixedPositions: full robot positions, used for the joints outside the group.
        GroupStateMapping(std::shared_ptr<const RobotModel> model, const PlanningGroup& group,
                          std::vector<double> fixedPositions);

        /// Writes all robot positions: the group's from the state, the others from fixedPositions. No
        /// allocation.
        void toFull(const ompl::base::StateSpace& space, const ompl::base::State* state,
                    double* fullPositions) const;
        /// Writes the group's variables of fullPositions into state. No allocation.
        void fromFull(const ompl::base::StateSpace& space, const double* fullPositions,
                      ompl::base::State* state) const;

        const std::shared_ptr<const RobotModel>& model() const { return model_; }
        const std::vector<int>& variables() const { return variables_; }
        const std::vector<double>& fixedPositions() const { return fixedPositions_; }
        void setFixedPositions(std::vector<double> fixedPositions);

      private:
        /// Where group variable i lives in a state: component (-1 for a plain RealVector space), index, SO2
        /// or not.
        struct Slot
        {
            int component;
            int index;
            bool so2;
        };
        double* valueAddress(const ompl::base::StateSpace& space, ompl::base::State* state,
                             std::size_t i) const;

        std::shared_ptr<const RobotModel> model_;
        std::vector<int> variables_;
        std::vector<Slot> slots_;
        std::vector<double> fixedPositions_;
    };
}  // namespace ompl_mgs
