#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/planners/FocalSearch.h>
#include <ompl_mgs/planners/MGS.h>
#include <ompl_mgs/planners/MHAStar.h>
#include <ompl_mgs/planners/PlannerRegistry.h>
#include <ompl_mgs/planners/WAStar.h>

#include <algorithm>
#include <cctype>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_mgs
{
    namespace
    {
        std::string lowerCase(std::string s)
        {
            std::transform(s.begin(), s.end(), s.begin(),
                           [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
            return s;
        }

        template <class P>
        ob::PlannerAllocator allocatorOf()
        {
            return [](const ob::SpaceInformationPtr& si) -> ob::PlannerPtr
            {
                return std::make_shared<P>(si);
            };
        }

        std::string joined(const std::vector<std::string>& items)
        {
            std::string out;
            for (const auto& s : items)
                out += (out.empty() ? "" : ", ") + s;
            return out;
        }
    }  // namespace

    PlannerRegistry PlannerRegistry::withDefaults()
    {
        PlannerRegistry r;
        r.add("MGS", allocatorOf<MGS>());
        r.add("WAStar", allocatorOf<WAStar>());
        r.add("FocalSearch", allocatorOf<FocalSearch>());
        r.add("MHAStar", allocatorOf<MHAStar>());
        r.add("RRTConnect", allocatorOf<og::RRTConnect>());
        r.add("BiTRRT", allocatorOf<og::BiTRRT>());
        r.add("PRM", allocatorOf<og::PRM>());
        r.add("RRT", allocatorOf<og::RRT>());
        r.add("BiEST", allocatorOf<og::BiEST>());
        r.add("RRTstar", allocatorOf<og::RRTstar>());
        return r;
    }

    void PlannerRegistry::add(const std::string& name, ob::PlannerAllocator allocator)
    {
        if (name.empty())
            throw InputError("PlannerRegistry::add", "empty planner name");
        if (!allocator)
            throw InputError("PlannerRegistry::add", "no allocator for '" + name + "'");
        const std::string key = lowerCase(name);
        for (Entry& e : entries_)
            if (e.key == key)
            {
                e.name = name;
                e.allocator = std::move(allocator);
                return;
            }
        entries_.push_back(Entry{name, key, std::move(allocator)});
    }

    const PlannerRegistry::Entry* PlannerRegistry::find(const std::string& name) const
    {
        const std::string key = lowerCase(name);
        for (const Entry& e : entries_)
            if (e.key == key)
                return &e;
        return nullptr;
    }

    bool PlannerRegistry::contains(const std::string& name) const
    {
        return find(name) != nullptr;
    }

    std::vector<std::string> PlannerRegistry::names() const
    {
        std::vector<std::string> out;
        for (const Entry& e : entries_)
            out.push_back(e.name);
        return out;
    }

    const ob::PlannerAllocator& PlannerRegistry::allocator(const std::string& name) const
    {
        const Entry* e = find(name);
        if (e == nullptr)
            throw InputError("planner '" + name + "'", "unknown planner (known: " + joined(names()) + ")");
        return e->allocator;
    }

    ob::PlannerPtr PlannerRegistry::create(const std::string& name, const ob::SpaceInformationPtr& si) const
    {
        return allocator(name)(si);
    }

    void applyPlannerParams(ob::Planner& planner, const std::vector<std::string>& settings,
                            const std::string& where)
    {
        ob::ParamSet& params = planner.params();
        for (const std::string& setting : settings)
        {
            const std::size_t eq = setting.find('=');
            if (eq == std::string::npos || eq == 0)
                throw InputError(where, "'" + setting + "' is not KEY=VALUE");
            const std::string key = setting.substr(0, eq);
            const std::string value = setting.substr(eq + 1);
            if (!params.hasParam(key))
            {
                std::vector<std::string> valid;
                params.getParamNames(valid);
                std::sort(valid.begin(), valid.end());
                throw InputError(where + ": " + key, "unknown parameter of " + planner.getName() +
                                                         " (valid: " + joined(valid) + ")");
            }
            bool accepted = false;
            try
            {
                accepted = params.setParam(key, value);
            }
            catch (const InputError&)
            {
                throw;
            }
            catch (const std::exception& e)
            {
                // OMPL reports unparsable numbers by exception; say which key and value.
                throw InputError(where + ": " + key, "value '" + value + "' rejected: " + e.what());
            }
            if (!accepted)
                throw InputError(where + ": " + key,
                                 "value '" + value + "' rejected by " + planner.getName());
        }
    }
}  // namespace ompl_mgs
