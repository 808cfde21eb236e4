#pragma once
// Bounds on numbers a user gives the programs, shared by mgs_plan, mgs_benchmark and the readers, so that a
// value that cannot be meant (1e308 s, 1.7e308 m of padding) is refused with a clear message instead of
// overflowing into an instant timeout or an infinite padding.

#include <ompl_mgs/InputError.h>

#include <cmath>
#include <sstream>
#include <string>

namespace ompl_mgs
{
    /// Seconds a planning run may be given: one day. Beyond that OMPL's clocks still work, but no query of
    /// ours is meant to run that long, and 1e308 would overflow them into an instant timeout.
    constexpr double MAX_PLANNING_TIME = 86400.0;
    /// Metres of link padding: a metre is already larger than any link of the robots we plan for; more is a
    /// unit mistake (millimetres given as metres).
    constexpr double MAX_PADDING = 1.0;

    namespace detail
    {
        inline std::string numberText(double value)
        {
            std::ostringstream out;
            out << value;
            return out.str();
        }
    }  // namespace detail

    /// value if it is a planning time in (0, MAX_PLANNING_TIME]. @throws InputError(where, ...) otherwise
    inline double checkedPlanningTime(double value, const std::string& where)
    {
        if (!std::isfinite(value) || !(value > 0.0) || value > MAX_PLANNING_TIME)
            throw InputError(where, "a time limit must be a number of seconds in (0, " +
                                        detail::numberText(MAX_PLANNING_TIME) + "], got " +
                                        detail::numberText(value));
        return value;
    }

    /// value if it is a padding in [0, MAX_PADDING]. @throws InputError(where, ...) otherwise
    inline double checkedPadding(double value, const std::string& where)
    {
        if (!std::isfinite(value) || !(value >= 0.0) || value > MAX_PADDING)
            throw InputError(where, "padding must be a number of metres in [0, " +
                                        detail::numberText(MAX_PADDING) + "], got " +
                                        detail::numberText(value));
        return value;
    }
}  // namespace ompl_mgs
