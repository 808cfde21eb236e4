#include <ompl_mgs/InputError.h>
#include <ompl_mgs/planners/FocalSearch.h>
#include <ompl_mgs/search/FocalHeuristic.h>
#include <ompl_mgs/search/FocalQueue.h>
#include <ompl_mgs/search/QueryHeuristics.h>
#include <ompl_mgs/search/SearchQueue.h>

#include <cmath>

namespace ompl_mgs
{
    namespace
    {
        static_assert(MAX_FOCAL_ORDERS <= FocalQueue::MAX_ORDERS,
                      "every focal_heuristic list fits the queue");

        /// OPEN by f = g + h, FOCAL = {f <= epsilon f_min} by h-hat (each order of the list in turn).
        class FocalPolicy : public SearchQueue
        {
          public:
            FocalPolicy(QueryHeuristics& heuristics, double epsilon)
                : heuristics_(heuristics), queue_(epsilon, heuristics.focalCount())
            {
            }
            void push(NodeId id, double g) override
            {
                double keys[FocalQueue::MAX_ORDERS];
                heuristics_.focalKeys(id, keys);
                queue_.push(id, g + heuristics_.h(id), keys);
            }
            bool empty() const override { return queue_.empty(); }
            NodeId pop() override { return queue_.pop(); }
            void clear() override { queue_.clear(); }

          private:
            QueryHeuristics& heuristics_;
            FocalQueue queue_;
        };
    }  // namespace

    FocalSearch::FocalSearch(const ompl::base::SpaceInformationPtr& si) : BestFirstPlanner(si, "FocalSearch")
    {
        setReopen(true);
        declareParam<double>("epsilon", this, &FocalSearch::setEpsilon, &FocalSearch::getEpsilon,
                             "1.:0.1:1000.");
        declareParam<std::string>("focal_heuristic", this, &FocalSearch::setFocalHeuristic,
                                  &FocalSearch::getFocalHeuristic);
    }

    void FocalSearch::setEpsilon(double epsilon)
    {
        epsilon_ = checkedWeight(epsilon, "epsilon");
        invalidate();
    }

    void FocalSearch::setFocalHeuristic(const std::string& name)
    {
        checkFocalHeuristicName(name, getName() + ": focal_heuristic");
        focalHeuristic_ = name;
        invalidate();
    }

    std::unique_ptr<SearchQueue> FocalSearch::makeQueue(QueryHeuristics& heuristics) const
    {
        return std::make_unique<FocalPolicy>(heuristics, epsilon_);
    }
}  // namespace ompl_mgs
