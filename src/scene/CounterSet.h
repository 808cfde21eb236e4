#pragma once
// Internal to the scene module: the counters one scratch set keeps. Only the thread holding the scratch set
// writes them (plain load + store, no locked instruction); any thread may read them (relaxed atomics).

#include <ompl_mgs/scene/CheckerCounters.h>

#include <array>
#include <atomic>
#include <cstddef>

namespace ompl_mgs
{
    /// CheckerCounters' fields by number (the order of kCounterFields).
    enum class Counter : std::size_t
    {
        States,
        InvalidStates,
        ByLimits,
        ByStatic,
        CoverFree,
        CoverContact,
        ByFcl,
        FclPairs,
        Motions,
        InvalidMotions,
        MotionStates,
        CertifiedSegments,
        FinerStates,
        Uncertifiable,
        ExactClearances
    };

    /// The fields of CheckerCounters, in Counter's order.
    inline constexpr std::uint64_t CheckerCounters::*kCounterFields[] = {
        &CheckerCounters::states,         &CheckerCounters::invalidStates,
        &CheckerCounters::byLimits,       &CheckerCounters::byStatic,
        &CheckerCounters::coverFree,      &CheckerCounters::coverContact,
        &CheckerCounters::byFcl,          &CheckerCounters::fclPairs,
        &CheckerCounters::motions,        &CheckerCounters::invalidMotions,
        &CheckerCounters::motionStates,   &CheckerCounters::certifiedSegments,
        &CheckerCounters::finerStates,    &CheckerCounters::uncertifiable,
        &CheckerCounters::exactClearances};

    class CounterSet
    {
      public:
        static constexpr std::size_t kSize = sizeof(kCounterFields) / sizeof(kCounterFields[0]);
        static_assert(kSize == static_cast<std::size_t>(Counter::ExactClearances) + 1,
                      "one field per counter");

        void add(Counter counter, std::uint64_t n = 1)
        {
            std::atomic<std::uint64_t>& v = values_[static_cast<std::size_t>(counter)];
            v.store(v.load(std::memory_order_relaxed) + n, std::memory_order_relaxed);
        }
        void addTo(CheckerCounters& total) const
        {
            for (std::size_t i = 0; i < kSize; ++i)
                total.*kCounterFields[i] += values_[i].load(std::memory_order_relaxed);
        }
        void reset()
        {
            for (auto& v : values_)
                v.store(0, std::memory_order_relaxed);
        }

      private:
        std::array<std::atomic<std::uint64_t>, kSize> values_{};
    };
}  // namespace ompl_mgs
