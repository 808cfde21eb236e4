#include "SavedPlan.h"

#include <ompl_mgs/InputError.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>

namespace ompl_mgs
{
    namespace
    {
        std::string joined(const std::vector<std::string>& names)
        {
            std::string text;
            for (const std::string& n : names)
                text += (text.empty() ? "" : ", ") + n;
            return text;
        }

        std::string text(const YAML::Node& node, const std::string& where, const std::string& fallback)
        {
            if (!node)
                return fallback;
            if (!node.IsScalar())
                throw InputError(where, "expected a string");
            return node.as<std::string>();
        }
    }  // namespace

    SavedPlan readSavedPlan(const std::string& file, const ProblemContext& context)
    {
        YAML::Node root;
        try
        {
            // JSON is YAML (flow style): mgs_plan's files read with the YAML parser the project has.
            root = YAML::LoadFile(file);
        }
        catch (const YAML::BadFile&)
        {
            throw InputError(file, "cannot read the plan file");
        }
        catch (const YAML::Exception& e)
        {
            throw InputError(file, std::string("not a plan file (mgs_plan --json): ") + e.what());
        }
        if (!root.IsMap())
            throw InputError(file, "not a plan file (mgs_plan --json): expected an object");

        SavedPlan plan;
        plan.planner = text(root["planner"], file + ": planner", "(unknown planner)");
        plan.status = text(root["status"], file + ": status", "(no status)");
        if (root["exact"])
            plan.exact = root["exact"].as<bool>(false);

        if (const YAML::Node counters = root["counters"]; counters && counters.IsMap())
            for (const auto& entry : counters)
                if (entry.second.IsScalar())
                    plan.counters[entry.first.as<std::string>()] = entry.second.as<std::string>();

        // The group's variable names; the file's columns map onto them by name.
        std::vector<std::string> groupNames;
        for (int v : context.group.variables)
            groupNames.push_back(context.robot->variableNames()[static_cast<std::size_t>(v)]);
        const YAML::Node names = root["joint_names"];
        if (!names || !names.IsSequence())
            throw InputError(file + ": joint_names", "missing: expected the list of the path's joint names");
        std::vector<std::size_t> column;  // file column -> group variable index
        std::vector<bool> seen(groupNames.size(), false);
        for (std::size_t i = 0; i < names.size(); ++i)
        {
            const std::string name = text(names[i], file + ": joint_names[" + std::to_string(i) + "]", "");
            const auto it = std::find(groupNames.begin(), groupNames.end(), name);
            if (it == groupNames.end())
                throw InputError(file + ": joint_names[" + std::to_string(i) + "]",
                                 "'" + name + "' is not a joint of group '" + context.group.name +
                                     "' of robot '" + context.robot->name() +
                                     "' (its joints: " + joined(groupNames) + ")");
            const std::size_t g = static_cast<std::size_t>(it - groupNames.begin());
            if (seen[g])
                throw InputError(file + ": joint_names[" + std::to_string(i) + "]",
                                 "'" + name + "' appears twice");
            seen[g] = true;
            column.push_back(g);
        }
        std::vector<std::string> missing;
        for (std::size_t g = 0; g < groupNames.size(); ++g)
            if (!seen[g])
                missing.push_back(groupNames[g]);
        if (!missing.empty())
            throw InputError(file + ": joint_names",
                             "lacks joints of group '" + context.group.name + "': " + joined(missing));

        const YAML::Node path = root["path"];
        if (!path || !path.IsSequence())
            throw InputError(file + ": path", "missing: expected a list of states");
        std::vector<double> values(groupNames.size());
        for (std::size_t i = 0; i < path.size(); ++i)
        {
            const std::string where = file + ": path[" + std::to_string(i) + "]";
            const YAML::Node row = path[i];
            if (!row.IsSequence() || row.size() != column.size())
                throw InputError(
                    where, "expected " + std::to_string(column.size()) + " numbers, one per joint name");
            for (std::size_t k = 0; k < column.size(); ++k)
            {
                double v = 0.0;
                try
                {
                    v = row[k].as<double>();
                }
                catch (const YAML::Exception&)
                {
                    throw InputError(where, "value " + std::to_string(k) + " is not a number");
                }
                if (!std::isfinite(v))
                    throw InputError(where, "value " + std::to_string(k) + " is not finite");
                values[column[k]] = v;
            }
            ompl::base::ScopedState<> state(context.space);
            context.space->copyFromReals(state.get(), values);
            plan.states.push_back(state);
        }
        return plan;
    }
}  // namespace ompl_mgs
