#pragma once
// The queue policy of a BestFirstSearch: which state it expands next. The search hands it ids whose g it has
// set; the queue computes its own keys (g + w h for weighted A*; f and h-hat for focal search).

#include <ompl_mgs/search/NodeId.h>

namespace ompl_mgs
{
    class SearchQueue
    {
      public:
        virtual ~SearchQueue() = default;
        /// Inserts id for cost-to-come g, or moves it to the keys of that g if present.
        virtual void push(NodeId id, double g) = 0;
        virtual bool empty() const = 0;
        /// Takes the state to expand next out of the queue (the queue is not empty).
        virtual NodeId pop() = 0;
        /// The state last popped passed its checks and is expanded now (a popped state that fails its lazy
        /// edge check is pushed again instead).
        virtual void closed(NodeId) {}
        virtual void clear() = 0;
    };
}  // namespace ompl_mgs
