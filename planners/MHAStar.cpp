#include <ompl_mgs/InputError.h>
#include <ompl_mgs/planners/MHAStar.h>
#include <ompl_mgs/search/OpenList.h>
#include <ompl_mgs/search/QueryHeuristics.h>
#include <ompl_mgs/search/SearchQueue.h>

#include <cmath>
#include <sstream>

namespace ompl_mgs
{
    namespace
    {
        /// The queues of shared MHA*: OPEN_0 (anchor) and OPEN_1..n, with the anchor's and the inadmissible
        /// queues' closed sets. Queue i > 0 holds a state only while its key is within w2 of the state's
        /// anchor key (the shared-MHA* insertion rule), and only if no inadmissible queue has expanded it;
        /// OPEN_0 holds it unless the anchor has expanded it.
        class MhaQueues : public SearchQueue
        {
          public:
            MhaQueues(QueryHeuristics& heuristics, double w1, double w2)
                : heuristics_(heuristics), w1_(w1), w2_(w2), open_(heuristics.extraCount() + 1)
            {
            }

            void push(NodeId id, double g) override
            {
                grow(id);
                const double key0 = g + w1_ * heuristics_.h(id);
                if (!closedAnchor_[id])
                    open_[0].push(id, key0);
                if (closedInad_[id])
                    return;
                for (std::size_t i = 1; i < open_.size(); ++i)
                {
                    const double key = g + w1_ * heuristics_.hExtra(i - 1, id);
                    if (key <= w2_ * key0)
                        open_[i].push(id, key);
                    else
                        open_[i].remove(id);
                }
            }

            bool empty() const override
            {
                for (const OpenList& o : open_)
                    if (!o.empty())
                        return false;
                return true;
            }

            NodeId pop() override
            {
                // Round robin over the inadmissible queues; each turn either that queue (when its best key is
                // within w2 of the anchor's) or the anchor expands.
                const std::size_t n = open_.size() - 1;
                for (std::size_t tries = 0; tries < std::max<std::size_t>(n, 1); ++tries)
                {
                    const std::size_t i = n == 0 ? 0 : next_;
                    next_ = n == 0 ? 0 : next_ % n + 1;
                    if (i > 0 && !open_[i].empty() &&
                        (open_[0].empty() || open_[i].topKey() <= w2_ * open_[0].topKey()))
                        return take(i);
                    if (!open_[0].empty())
                        return take(0);
                }
                for (std::size_t i = 1; i < open_.size(); ++i)  // the anchor is empty: any inadmissible state
                    if (!open_[i].empty())
                        return take(i);
                return take(0);
            }

            void closed(NodeId id) override
            {
                (last_ == 0 ? closedAnchor_ : closedInad_)[id] = 1;
                for (OpenList& o : open_)
                    o.remove(id);
            }

            void clear() override
            {
                for (OpenList& o : open_)
                    o.clear();
                closedAnchor_.clear();
                closedInad_.clear();
                next_ = 1;
            }

          private:
            NodeId take(std::size_t i)
            {
                last_ = i;
                return open_[i].pop();
            }
            void grow(NodeId id)
            {
                if (id >= closedAnchor_.size())
                {
                    closedAnchor_.resize(std::size_t(id) + 1 + closedAnchor_.size() / 2, 0);
                    closedInad_.resize(closedAnchor_.size(), 0);
                }
            }

            QueryHeuristics& heuristics_;
            double w1_;
            double w2_;
            std::vector<OpenList> open_;
            std::vector<std::uint8_t> closedAnchor_;
            std::vector<std::uint8_t> closedInad_;
            std::size_t next_ = 1;
            std::size_t last_ = 0;
        };
    }  // namespace

    MHAStar::MHAStar(const ompl::base::SpaceInformationPtr& si) : BestFirstPlanner(si, "MHAStar")
    {
        setReopen(true);  // the queues decide what may be expanded again (their closed sets)
        declareParam<double>("weight", this, &MHAStar::setWeight, &MHAStar::getWeight, "1.:0.1:1000.");
        declareParam<double>("anchor_weight", this, &MHAStar::setAnchorWeight, &MHAStar::getAnchorWeight,
                             "1.:0.1:1000.");
        declareParam<std::string>("heuristics", this, &MHAStar::setHeuristics, &MHAStar::getHeuristics);
    }

    void MHAStar::setWeight(double weight)
    {
        weight_ = checkedWeight(weight, "weight");
        invalidate();
    }

    void MHAStar::setAnchorWeight(double weight)
    {
        anchorWeight_ = checkedWeight(weight, "anchor_weight");
        invalidate();
    }

    void MHAStar::setHeuristics(const std::string& names)
    {
        std::vector<std::string> parsed;
        std::stringstream in(names);
        std::string name;
        while (std::getline(in, name, ','))
        {
            name.erase(0, name.find_first_not_of(" \t"));
            name.erase(name.find_last_not_of(" \t") + 1);
            checkExtraHeuristicName(name, getName() + ": heuristics");
            parsed.push_back(name);
        }
        if (parsed.empty())
            throw InputError(getName() + ": heuristics", "give at least one of " + validExtraHeuristics());
        heuristics_ = std::move(parsed);
        invalidate();
    }

    std::string MHAStar::getHeuristics() const
    {
        std::string text;
        for (const std::string& h : heuristics_)
            text += (text.empty() ? "" : ",") + h;
        return text;
    }

    std::unique_ptr<SearchQueue> MHAStar::makeQueue(QueryHeuristics& heuristics) const
    {
        return std::make_unique<MhaQueues>(heuristics, weight_, anchorWeight_);
    }
}  // namespace ompl_mgs
