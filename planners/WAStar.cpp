#include <ompl_mgs/InputError.h>
#include <ompl_mgs/planners/WAStar.h>
#include <ompl_mgs/search/OpenList.h>
#include <ompl_mgs/search/QueryHeuristics.h>
#include <ompl_mgs/search/SearchQueue.h>

#include <cmath>

namespace ompl_mgs
{
    namespace
    {
        /// OPEN ordered by g + weight * h, ties by insertion order.
        class WeightedQueue : public SearchQueue
        {
          public:
            WeightedQueue(QueryHeuristics& heuristics, double weight)
                : heuristics_(heuristics), weight_(weight)
            {
            }
            void push(NodeId id, double g) override { open_.push(id, g + weight_ * heuristics_.h(id)); }
            bool empty() const override { return open_.empty(); }
            NodeId pop() override { return open_.pop(); }
            void clear() override { open_.clear(); }

          private:
            QueryHeuristics& heuristics_;
            double weight_;
            OpenList open_;
        };
    }  // namespace

    WAStar::WAStar(const ompl::base::SpaceInformationPtr& si) : BestFirstPlanner(si, "WAStar")
    {
        declareParam<double>("weight", this, &WAStar::setWeight, &WAStar::getWeight, "1.:0.1:1000.");
    }

    void WAStar::setWeight(double weight)
    {
        weight_ = checkedWeight(weight, "weight");
        invalidate();
    }

    std::unique_ptr<SearchQueue> WAStar::makeQueue(QueryHeuristics& heuristics) const
    {
        return std::make_unique<WeightedQueue>(heuristics, weight_);
    }
}  // namespace ompl_mgs
