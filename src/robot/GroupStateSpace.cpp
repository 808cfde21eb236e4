#include <ompl_mgs/robot/GroupStateSpace.h>

#include <cmath>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>

#include <ompl_mgs/InputError.h>

namespace ob = ompl::base;

namespace ompl_mgs
{
    namespace
    {
        struct Layout
        {
            bool compound = false;
            // per group variable: component, index in component, SO2
            std::vector<int> component, index;
            std::vector<char> so2;
        };

        bool floatingVariable(const RobotModel& model, int v)
        {
            for (std::size_t j = 0; j < model.jointCount(); ++j)
            {
                const Joint& joint = model.joint(j);
                if (joint.variableCount > 0 && v >= joint.firstVariable &&
                    v < joint.firstVariable + joint.variableCount)
                    return joint.type == JointType::Floating;
            }
            return false;
        }

        /// The one rule deciding both the space and the mapping, so they cannot disagree.
        Layout layoutOf(const RobotModel& model, const PlanningGroup& group)
        {
            Layout layout;
            int components = 0;
            bool lastWasVector = false;
            int lastIndex = 0;
            for (int v : group.variables)
            {
                const std::string where =
                    "group '" + group.name + "' variable '" + model.variableNames()[v] + "'";
                if (floatingVariable(model, v))
                    throw InputError(where, "floating joints cannot be planned in a group state space");
                if (model.variableIsAngle(v))
                {
                    layout.compound = true;
                    layout.component.push_back(components++);
                    layout.index.push_back(0);
                    layout.so2.push_back(1);
                    lastWasVector = false;
                    continue;
                }
                if (!model.variableBounded(v))
                    throw InputError(where, "needs finite limits to be planned");
                if (!lastWasVector)
                {
                    ++components;
                    lastIndex = 0;
                }
                layout.component.push_back(components - 1);
                layout.index.push_back(lastIndex++);
                layout.so2.push_back(0);
                lastWasVector = true;
            }
            if (!layout.compound)
                for (std::size_t i = 0; i < layout.component.size(); ++i)
                    layout.component[i] = -1;
            return layout;
        }

        double wrapAngle(double angle)
        {
            // into [-pi, pi), as SO2StateSpace::enforceBounds does
            double v = std::fmod(angle + M_PI, 2.0 * M_PI);
            if (v < 0)
                v += 2.0 * M_PI;
            return v - M_PI;
        }
    }  // namespace

    ob::StateSpacePtr makeGroupStateSpace(const RobotModel& model, const PlanningGroup& group)
    {
        if (group.variables.empty())
            throw InputError("group '" + group.name + "'", "has no variables to plan");
        const Layout layout = layoutOf(model, group);
        const auto& names = model.variableNames();
        if (!layout.compound)
        {
            auto space = std::make_shared<ob::RealVectorStateSpace>(group.variables.size());
            ob::RealVectorBounds bounds(group.variables.size());
            for (std::size_t i = 0; i < group.variables.size(); ++i)
            {
                bounds.setLow(i, model.variableLower(group.variables[i]));
                bounds.setHigh(i, model.variableUpper(group.variables[i]));
                space->setDimensionName(i, names[group.variables[i]]);
            }
            space->setBounds(bounds);
            space->setName(group.name);
            space->setup();
            return space;
        }

        auto space = std::make_shared<ob::CompoundStateSpace>();
        std::size_t i = 0;
        while (i < group.variables.size())
        {
            if (layout.so2[i])
            {
                auto so2 = std::make_shared<ob::SO2StateSpace>();
                so2->setName(group.name + "/" + names[group.variables[i]]);
                space->addSubspace(so2, 1.0);
                ++i;
                continue;
            }
            std::size_t end = i;
            while (end < group.variables.size() && !layout.so2[end])
                ++end;
            auto vector = std::make_shared<ob::RealVectorStateSpace>(end - i);
            ob::RealVectorBounds bounds(end - i);
            for (std::size_t k = i; k < end; ++k)
            {
                bounds.setLow(k - i, model.variableLower(group.variables[k]));
                bounds.setHigh(k - i, model.variableUpper(group.variables[k]));
                vector->setDimensionName(k - i, names[group.variables[k]]);
            }
            vector->setBounds(bounds);
            vector->setName(group.name + "/" + names[group.variables[i]]);
            space->addSubspace(vector, 1.0);
            i = end;
        }
        space->setName(group.name);
        space->lock();
        space->setup();  // value locations, so that copyToReals works before a SpaceInformation exists
        return space;
    }

    GroupStateMapping::GroupStateMapping(std::shared_ptr<const RobotModel> model, const PlanningGroup& group,
                                         std::vector<double> fixedPositions)
        : model_(std::move(model)), variables_(group.variables)
    {
        const Layout layout = layoutOf(*model_, group);
        for (std::size_t i = 0; i < variables_.size(); ++i)
            slots_.push_back(Slot{layout.component[i], layout.index[i], layout.so2[i] != 0});
        setFixedPositions(std::move(fixedPositions));
    }

    void GroupStateMapping::setFixedPositions(std::vector<double> fixedPositions)
    {
        if (fixedPositions.size() != model_->variableCount())
            throw InputError("group state mapping", "expected " + std::to_string(model_->variableCount()) +
                                                        " robot positions, got " +
                                                        std::to_string(fixedPositions.size()));
        fixedPositions_ = std::move(fixedPositions);
    }

    double* GroupStateMapping::valueAddress(const ob::StateSpace& /*space*/, ob::State* state,
                                            std::size_t i) const
    {
        const Slot& slot = slots_[i];
        ob::State* component =
            slot.component < 0 ? state : state->as<ob::CompoundState>()->components[slot.component];
        if (slot.so2)
            return &component->as<ob::SO2StateSpace::StateType>()->value;
        return &component->as<ob::RealVectorStateSpace::StateType>()->values[slot.index];
    }

    void GroupStateMapping::toFull(const ob::StateSpace& space, const ob::State* state,
                                   double* fullPositions) const
    {
        for (std::size_t i = 0; i < fixedPositions_.size(); ++i)
            fullPositions[i] = fixedPositions_[i];
        for (std::size_t i = 0; i < variables_.size(); ++i)
            fullPositions[variables_[i]] = *valueAddress(space, const_cast<ob::State*>(state), i);
    }

    void GroupStateMapping::fromFull(const ob::StateSpace& space, const double* fullPositions,
                                     ob::State* state) const
    {
        for (std::size_t i = 0; i < variables_.size(); ++i)
        {
            const double value = fullPositions[variables_[i]];
            *valueAddress(space, state, i) = slots_[i].so2 ? wrapAngle(value) : value;
        }
    }
}  // namespace ompl_mgs
