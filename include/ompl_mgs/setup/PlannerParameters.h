#pragma once
// Planner parameters given as text (mgs_plan's --param KEY=VALUE, the params of a benchmark configuration),
// parsed by us against what the planner declared, before OMPL sees them. OMPL's own parsing (std::stoul and
// friends) wraps -5 into 4294967291 for an unsigned parameter, truncates 1.5 to 1, takes "12abc" as 12 and
// reports "abc" with exception text over several lines. Here every value must be, in full:
//  - bool: true, false, 1 or 0;
//  - a whole-number type: a whole number that fits the type (no sign for unsigned types);
//  - float, double, long double: a finite number;
//  - std::string: any text;
// and lie in the planner's declared range suggestion ("lower:upper", "lower:step:upper") or be one of its
// listed values ("a,b,c"), when it declared one. A setter's own refusal (our planners throw InputError) is
// passed on with the same where.

#include <ompl/base/Planner.h>

#include <string>
#include <utility>
#include <vector>

namespace ompl_mgs
{
    /// "KEY=VALUE" split at the first '='. @throws InputError(where, ...) when there is no key or no '='
    std::pair<std::string, std::string> splitPlannerSetting(const std::string& setting,
                                                            const std::string& where);

    /// Checks value against planner's declared parameter key and sets it.
    /// @throws InputError(where, "PLANNER parameter 'KEY' ...: got 'VALUE'") naming the valid keys when key
    /// is unknown, the expected type or range when value does not fit, or the setter's reason when it refuses
    void setPlannerParameter(ompl::base::Planner& planner, const std::string& key, const std::string& value,
                             const std::string& where);

    /// setPlannerParameter for every "KEY=VALUE" of settings; each message's where is prefix + " " + setting.
    void setPlannerParameters(ompl::base::Planner& planner, const std::vector<std::string>& settings,
                              const std::string& prefix);
}  // namespace ompl_mgs
