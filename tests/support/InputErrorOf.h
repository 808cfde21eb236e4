#pragma once
// What InputError a call throws, for tests of bad input (the message, or its where and problem parts).

#include <ompl_mgs/InputError.h>

#include <optional>
#include <string>

namespace ompl_mgs
{
    namespace test
    {
        /// The InputError that calling action throws, or none (other exceptions pass through).
        template <typename Action>
        std::optional<InputError> inputErrorThrownBy(Action&& action)
        {
            try
            {
                action();
            }
            catch (const InputError& e)
            {
                return e;
            }
            return std::nullopt;
        }

        /// The message of the InputError that calling action throws ("" when it throws none).
        template <typename Action>
        std::string inputErrorOf(Action&& action)
        {
            const std::optional<InputError> error = inputErrorThrownBy(action);
            return error ? error->what() : "";
        }
    }  // namespace test
}  // namespace ompl_mgs
