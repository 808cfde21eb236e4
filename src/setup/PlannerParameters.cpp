#include <ompl/base/GenericParam.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/setup/PlannerParameters.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <optional>
#include <sstream>

namespace ompl_mgs
{
    namespace
    {
        enum class Kind
        {
            Boolean,
            Signed,
            Unsigned,
            Real,
            Text,
            Unknown
        };

        /// What a declared parameter holds, and for whole numbers the bounds of its type.
        struct ParameterType
        {
            Kind kind{Kind::Unknown};
            long double lowest{0};
            long double highest{0};
        };

        template <typename T>
        bool is(const ompl::base::GenericParam& param)
        {
            return dynamic_cast<const ompl::base::SpecificParam<T>*>(&param) != nullptr;
        }

        /// The kind and the finite bounds of numeric type T.
        template <typename T>
        ParameterType numeric(Kind kind)
        {
            return {kind, static_cast<long double>(std::numeric_limits<T>::lowest()),
                    static_cast<long double>(std::numeric_limits<T>::max())};
        }

        /// The types OMPL's SpecificParam supports (GenericParam.h); char is read as a number, as OMPL does.
        ParameterType typeOf(const ompl::base::GenericParam& p)
        {
            if (is<bool>(p))
                return {Kind::Boolean};
            if (is<int>(p))
                return numeric<int>(Kind::Signed);
            if (is<long>(p))
                return numeric<long>(Kind::Signed);
            if (is<long long>(p))
                return numeric<long long>(Kind::Signed);
            if (is<char>(p))
                return numeric<char>(Kind::Signed);
            if (is<unsigned int>(p))
                return numeric<unsigned int>(Kind::Unsigned);
            if (is<unsigned long>(p))
                return numeric<unsigned long>(Kind::Unsigned);
            if (is<unsigned long long>(p))
                return numeric<unsigned long long>(Kind::Unsigned);
            if (is<float>(p))
                return numeric<float>(Kind::Real);  // the bounds of its type, as for whole numbers
            if (is<double>(p))
                return numeric<double>(Kind::Real);
            if (is<long double>(p))
                return numeric<long double>(Kind::Real);
            if (is<std::string>(p))
                return {Kind::Text};
            return {};
        }

        std::string lowerCase(std::string s)
        {
            std::transform(s.begin(), s.end(), s.begin(),
                           [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
            return s;
        }

        std::string numberText(long double value)
        {
            std::ostringstream out;
            out.precision(17);
            out << value;
            return out.str();
        }

        /// The whole text as a number (strtold: decimal, exponent; no trailing characters), if it is one.
        std::optional<long double> fullNumber(const std::string& text)
        {
            if (text.empty() || std::isspace(static_cast<unsigned char>(text.front())))
                return std::nullopt;
            char* end = nullptr;
            errno = 0;
            const long double value = std::strtold(text.c_str(), &end);
            if (end != text.c_str() + text.size() || errno == ERANGE)
                return std::nullopt;
            return value;
        }

        /// The whole text as a whole number of the type, if it is one.
        std::optional<long double> fullWholeNumber(const std::string& text, const ParameterType& type)
        {
            const bool digits =
                !text.empty() &&
                std::all_of(text.begin() + ((text[0] == '-' || text[0] == '+') ? 1 : 0), text.end(),
                            [](unsigned char c) { return std::isdigit(c) != 0; }) &&
                text.find_first_of("0123456789") != std::string::npos;
            if (!digits || (type.kind == Kind::Unsigned && text[0] == '-'))
                return std::nullopt;
            const std::optional<long double> value = fullNumber(text);
            if (!value || *value < type.lowest || *value > type.highest)
                return std::nullopt;
            return value;
        }

        /// The declared range suggestion as bounds ("lower:upper" or "lower:step:upper"), if it is one.
        std::optional<std::pair<long double, long double>> rangeOf(const std::string& suggestion)
        {
            const std::size_t first = suggestion.find(':');
            if (first == std::string::npos)
                return std::nullopt;
            const std::size_t last = suggestion.rfind(':');
            const std::optional<long double> lower = fullNumber(suggestion.substr(0, first));
            const std::optional<long double> upper = fullNumber(suggestion.substr(last + 1));
            if (!lower || !upper || *lower > *upper)
                return std::nullopt;
            return std::make_pair(*lower, *upper);
        }

        /// The declared list of values ("a,b,c"), if the suggestion is one.
        std::vector<std::string> choicesOf(const std::string& suggestion)
        {
            std::vector<std::string> choices;
            if (suggestion.find(',') == std::string::npos || suggestion.find(':') != std::string::npos)
                return choices;
            std::stringstream list(suggestion);
            for (std::string item; std::getline(list, item, ',');)
                choices.push_back(item);
            return choices;
        }

        std::string joined(const std::vector<std::string>& items)
        {
            std::string out;
            for (const std::string& item : items)
                out += (out.empty() ? "" : ", ") + item;
            return out;
        }

        /// The value as OMPL's setter is to read it, or the reason it does not fit.
        struct Checked
        {
            std::string value;
            std::string problem;  ///< "" when the value fits
        };

        Checked check(const ompl::base::GenericParam& param, const std::string& value)
        {
            const ParameterType type = typeOf(param);
            Checked result{value, ""};
            std::optional<long double> number;
            switch (type.kind)
            {
                case Kind::Boolean:
                {
                    const std::string v = lowerCase(value);
                    if (v == "true" || v == "1")
                        result.value = "1";
                    else if (v == "false" || v == "0")
                        result.value = "0";
                    else
                        result.problem = "takes true or false";
                    return result;  // its suggestion, "0,1", says nothing more
                }
                case Kind::Signed:
                case Kind::Unsigned:
                    number = fullWholeNumber(value, type);
                    if (!number)
                        return {value, std::string("takes a whole number") +
                                           (type.kind == Kind::Unsigned ? " >= 0" : "") +
                                           " that fits its type (" + numberText(type.lowest) + " to " +
                                           numberText(type.highest) + ")"};
                    // OMPL reads it again with std::stoi and friends: give them plain digits.
                    result.value = type.kind == Kind::Unsigned
                                       ? std::to_string(static_cast<unsigned long long>(*number))
                                       : std::to_string(static_cast<long long>(*number));
                    break;
                case Kind::Real:
                    number = fullNumber(value);
                    if (!number || !std::isfinite(*number) || *number < type.lowest || *number > type.highest)
                        return {value, "takes a finite number"};
                    break;
                case Kind::Text:
                case Kind::Unknown:
                    break;
            }
            const std::string& suggestion = param.getRangeSuggestion();
            const std::optional<std::pair<long double, long double>> range = rangeOf(suggestion);
            if (number.has_value() && range.has_value())
            {
                const long double v = number.value();
                if (v < range->first || v > range->second)
                    result.problem = "takes values in [" + numberText(range->first) + ", " +
                                     numberText(range->second) + "] (its declared range)";
                return result;
            }
            const std::vector<std::string> choices = choicesOf(suggestion);
            if (!choices.empty() && std::find(choices.begin(), choices.end(), value) == choices.end())
                result.problem = "takes one of " + joined(choices);
            return result;
        }
    }  // namespace

    std::pair<std::string, std::string> splitPlannerSetting(const std::string& setting,
                                                            const std::string& where)
    {
        const std::size_t eq = setting.find('=');
        if (eq == std::string::npos || eq == 0)
            throw InputError(where, "'" + setting + "' is not KEY=VALUE");
        return {setting.substr(0, eq), setting.substr(eq + 1)};
    }

    void setPlannerParameter(ompl::base::Planner& planner, const std::string& key, const std::string& value,
                             const std::string& where)
    {
        ompl::base::ParamSet& params = planner.params();
        const std::string parameter = planner.getName() + " parameter '" + key + "'";
        if (!params.hasParam(key))
        {
            std::vector<std::string> valid;
            params.getParamNames(valid);
            std::sort(valid.begin(), valid.end());
            throw InputError(where, planner.getName() + " has no parameter '" + key +
                                        "' (valid: " + joined(valid) + "), got '" + key + "=" + value + "'");
        }
        const Checked checked = check(*params.getParam(key), value);
        if (!checked.problem.empty())
            throw InputError(where, parameter + " " + checked.problem + ", got '" + value + "'");
        bool accepted = false;
        try
        {
            accepted = params.setParam(key, checked.value);
        }
        catch (const InputError& e)
        {
            // Our planners' setters say what is wrong ("MGS: epsilon: must be finite and >= 1, got 0.5").
            throw InputError(where, e.what());
        }
        catch (const std::exception& e)
        {
            std::string reason = e.what();
            std::replace(reason.begin(), reason.end(), '\n', ' ');
            throw InputError(where, parameter + " refused '" + value + "': " + reason);
        }
        if (!accepted)
            throw InputError(where, parameter + " refused '" + value + "'");
    }

    void setPlannerParameters(ompl::base::Planner& planner, const std::vector<std::string>& settings,
                              const std::string& prefix)
    {
        for (const std::string& setting : settings)
        {
            const std::string where = prefix + " " + setting;
            const auto [key, value] = splitPlannerSetting(setting, where);
            setPlannerParameter(planner, key, value, where);
        }
    }
}  // namespace ompl_mgs
