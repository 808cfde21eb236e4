// SRDF: planning groups (<chain>, <joint>, <link>, nested <group>) and <disable_collisions>.

#include <ompl_mgs/InputError.h>

#include <algorithm>
#include <boost/property_tree/ptree.hpp>
#include <set>
#include <sstream>

#include "RobotModelData.h"

namespace pt = boost::property_tree;

namespace ompl_mgs
{
    namespace
    {
        std::string attribute(const pt::ptree& element, const std::string& name, const std::string& where)
        {
            const auto attrs = element.find("<xmlattr>");
            if (attrs == element.not_found() || attrs->second.find(name) == attrs->second.not_found())
                throw InputError(where, "missing attribute '" + name + "'");
            return attrs->second.find(name)->second.data();
        }

        struct GroupSpec
        {
            const pt::ptree* element;
            std::string where;
        };

        class GroupBuilder
        {
          public:
            GroupBuilder(const std::map<std::string, GroupSpec>& specs, const RobotModel::Data& data,
                         const std::set<std::string>& virtualJoints = {})
                : specs_(specs), data_(data), virtualJoints_(virtualJoints)
            {
            }

            /// The joints of group name (indices), following nested groups; detects cycles.
            std::set<int> joints(const std::string& name, std::vector<std::string>& stack)
            {
                const auto cached = resolved_.find(name);
                if (cached != resolved_.end())
                    return cached->second;
                const GroupSpec& spec = specs_.at(name);
                if (std::find(stack.begin(), stack.end(), name) != stack.end())
                    throw InputError(spec.where, "group includes itself");
                stack.push_back(name);
                std::set<int> result;
                for (const auto& [tag, child] : *spec.element)
                {
                    if (tag == "chain")
                    {
                        const std::string where = spec.where + " <chain>";
                        const int base = link(attribute(child, "base_link", where), where + " base_link");
                        const int tip = link(attribute(child, "tip_link", where), where + " tip_link");
                        std::vector<int> chain;
                        int current = tip;
                        while (current != base)
                        {
                            if (current == 0)
                                throw InputError(where, "tip link '" + data_.linkNames[tip] +
                                                            "' is not below base link '" +
                                                            data_.linkNames[base] + "'");
                            chain.push_back(current - 1);  // the joint whose child is link current
                            current = data_.joints[current - 1].parentLink;
                        }
                        result.insert(chain.begin(), chain.end());
                    }
                    else if (tag == "joint")
                    {
                        const std::string where = spec.where + " <joint>";
                        const std::string jointName = attribute(child, "name", where);
                        // MoveIt's virtual joint (the base on the world: PR2's "base" group holds it) is
                        // not in the URDF; the robot's root stays where the URDF puts it.
                        if (virtualJoints_.count(jointName) != 0)
                            continue;
                        const auto it = data_.jointIndex.find(jointName);
                        if (it == data_.jointIndex.end())
                            throw InputError(where, "unknown joint '" + jointName + "'");
                        result.insert(it->second);
                    }
                    else if (tag == "link")
                    {
                        const std::string where = spec.where + " <link>";
                        const int l = link(attribute(child, "name", where), where);
                        if (l > 0)
                            result.insert(l - 1);
                    }
                    else if (tag == "group")
                    {
                        const std::string where = spec.where + " <group>";
                        const std::string sub = attribute(child, "name", where);
                        if (specs_.count(sub) == 0)
                            throw InputError(where, "unknown group '" + sub + "'");
                        const std::set<int> subJoints = joints(sub, stack);
                        result.insert(subJoints.begin(), subJoints.end());
                    }
                }
                stack.pop_back();
                resolved_[name] = result;
                return result;
            }

            int link(const std::string& name, const std::string& where) const
            {
                const auto it = data_.linkIndex.find(name);
                if (it == data_.linkIndex.end())
                    throw InputError(where, "unknown link '" + name + "'");
                return it->second;
            }

          private:
            const std::map<std::string, GroupSpec>& specs_;
            const RobotModel::Data& data_;
            const std::set<std::string>& virtualJoints_;
            std::map<std::string, std::set<int>> resolved_;
        };

        /// Base and tip of a group: its own first chain; else those of its first nested group; else the
        /// parent link of its first joint and the child link of its last joint.
        std::pair<std::string, std::string> baseAndTip(const std::string& name,
                                                       const std::map<std::string, GroupSpec>& specs,
                                                       const std::set<int>& joints,
                                                       const RobotModel::Data& data)
        {
            const pt::ptree& element = *specs.at(name).element;
            for (const auto& [tag, child] : element)
                if (tag == "chain")
                    return {attribute(child, "base_link", ""), attribute(child, "tip_link", "")};
            for (const auto& [tag, child] : element)
                if (tag == "group")
                {
                    const std::string sub = attribute(child, "name", "");
                    for (const auto& [subTag, subChild] : *specs.at(sub).element)
                        if (subTag == "chain")
                            return {attribute(subChild, "base_link", ""),
                                    attribute(subChild, "tip_link", "")};
                    break;
                }
            if (joints.empty())
                return {"", ""};
            return {data.linkNames[data.joints[*joints.begin()].parentLink],
                    data.linkNames[data.joints[*joints.rbegin()].childLink]};
        }
    }  // namespace

    std::vector<std::pair<int, int>> readSrdf(const std::string& srdfXml, const std::string& srdfWhere,
                                              RobotModel::Data& data)
    {
        const pt::ptree tree = readRobotXml(srdfXml, srdfWhere);
        const auto robotIt = tree.find("robot");

        std::map<std::string, GroupSpec> specs;
        std::set<std::string> virtualJoints;
        std::vector<std::pair<int, int>> disabled;
        GroupBuilder links(specs, data);
        for (const auto& [tag, element] : robotIt->second)
        {
            if (tag == "group")
            {
                const std::string name = attribute(element, "name", srdfWhere + " <group>");
                const std::string where = srdfWhere + ": group '" + name + "'";
                if (!specs.emplace(name, GroupSpec{&element, where}).second)
                    throw InputError(where, "group defined twice");
            }
            else if (tag == "virtual_joint")
                virtualJoints.insert(attribute(element, "name", srdfWhere + " <virtual_joint>"));
            else if (tag == "disable_collisions")
            {
                const std::string where = srdfWhere + " <disable_collisions>";
                const std::string a = attribute(element, "link1", where);
                const std::string b = attribute(element, "link2", where);
                const int ia = links.link(a, where + " link1");
                const int ib = links.link(b, where + " link2");
                if (ia != ib)
                    disabled.emplace_back(std::min(ia, ib), std::max(ia, ib));
            }
        }

        GroupBuilder builder(specs, data, virtualJoints);
        for (const auto& [name, spec] : specs)
        {
            std::vector<std::string> stack;
            const std::set<int> joints = builder.joints(name, stack);
            PlanningGroup group;
            group.name = name;
            for (int j : joints)  // joint indices are depth-first, so this is kinematic order
            {
                const Joint& joint = data.joints[j];
                group.jointNames.push_back(joint.name);
                for (int v = 0; v < joint.variableCount; ++v)
                    group.variables.push_back(joint.firstVariable + v);
            }
            const auto [base, tip] = baseAndTip(name, specs, joints, data);
            group.baseLink = base;
            group.tipLink = tip;
            data.groups[name] = group;
        }
        std::sort(disabled.begin(), disabled.end());
        disabled.erase(std::unique(disabled.begin(), disabled.end()), disabled.end());
        return disabled;
    }
}  // namespace ompl_mgs
