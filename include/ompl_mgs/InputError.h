#pragma once
// The one exception type for bad user input (files, fields, names, values).
// Its message always names where the problem is, so programs print it as it is and exit with status 2.

#include <stdexcept>
#include <string>

namespace ompl_mgs
{
    class InputError : public std::runtime_error
    {
    public:
        /// @param where the file (and, when known, "file: field") at fault
        /// @param what  what is wrong there, e.g. "unknown joint 'panda_joint9'"
        InputError(const std::string& where, const std::string& what)
          : std::runtime_error(where.empty() ? what : where + ": " + what), where_(where), what_(what)
        {
        }
        const std::string& where() const noexcept { return where_; }
        const std::string& problem() const noexcept { return what_; }

    private:
        std::string where_;
        std::string what_;
    };
}  // namespace ompl_mgs
