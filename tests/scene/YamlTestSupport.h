#pragma once
// Shared by the scene and request YAML tests: the InputError text of a parse (support/InputErrorOf.h),
// table-driven edits of a valid file that must fail with a given message, and write/read round trips.

#include <catch2/catch.hpp>
#include <cstdio>
#include <string>
#include <vector>

#include "support/InputErrorOf.h"

namespace ompl_mgs::test
{
    /// text with its first occurrence of from replaced by to; from must occur (else the edit tests nothing).
    inline std::string edited(const std::string& text, const std::string& from, const std::string& to)
    {
        const std::size_t at = text.find(from);
        REQUIRE(at != std::string::npos);
        std::string result = text;
        result.replace(at, from.size(), to);
        return result;
    }

    /// One edit of a valid file and the exact message reading the edited file must fail with.
    struct BrokenField
    {
        std::string from;
        std::string to;
        std::string error;
    };

    /// errorOf(text) is the InputError message of reading text; each edit must give its message.
    template <typename ErrorOf>
    void checkBrokenFields(const std::string& valid, const std::vector<BrokenField>& edits, ErrorOf errorOf)
    {
        REQUIRE(errorOf(valid) == "");
        for (const BrokenField& edit : edits)
        {
            INFO("replacing '" << edit.from << "' by '" << edit.to << "'");
            CHECK(errorOf(edited(valid, edit.from, edit.to)) == edit.error);
        }
    }

    /// Writes value as text, reads it back and writes it again: the same data and the same text. Returns what
    /// was read.
    template <typename T, typename ToText, typename Parse>
    T checkTextRoundTrip(const T& value, ToText toText, Parse parse)
    {
        const std::string text = toText(value);
        T back = parse(text, "written.yaml");
        CHECK(back == value);
        CHECK(toText(back) == text);
        return back;
    }

    /// The same through a file in the build tree (removed afterwards).
    template <typename T, typename Write, typename Read>
    void checkFileRoundTrip(const T& value, Write write, Read read, const std::string& fileName)
    {
        const std::string path = std::string(OMPL_MGS_BINARY_DIR) + "/" + fileName;
        write(value, path);
        CHECK(read(path) == value);
        std::remove(path.c_str());
    }
}  // namespace ompl_mgs::test
