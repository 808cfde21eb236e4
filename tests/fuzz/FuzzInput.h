#pragma once
// Shared by the fuzz targets: what counts as a finding. Bad input must end in ompl_mgs::InputError (the one
// exception the programs report as a one-line error); any other exception escapes to libFuzzer, which reports
// it as a crash, as it does sanitizer reports, crashes, timeouts and memory blow-ups.

#include <ompl_mgs/InputError.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

namespace ompl_mgs_fuzz
{
    inline std::string text(const std::uint8_t* data, std::size_t size)
    {
        return std::string(reinterpret_cast<const char*>(data), size);
    }

    /// Runs body on the input; InputError is the expected outcome of bad input.
    template <typename Body>
    int run(const std::uint8_t* data, std::size_t size, Body body)
    {
        try
        {
            body(text(data, size));
        }
        catch (const ompl_mgs::InputError&)
        {
        }
        return 0;
    }

    /// For readers with a writer: what reads must write and read back to the same value (the written text is
    /// a file of the same kind). parse(text, source) reads, toText(value) writes.
    template <typename Parse, typename ToText>
    int roundTrip(const std::uint8_t* data, std::size_t size, Parse parse, ToText toText)
    {
        return run(data, size,
                   [&](const std::string& input)
                   {
                       const auto value = parse(input, "input.yaml");
                       if (!(parse(toText(value), "written.yaml") == value))
                           std::abort();  // written and read back, the value changed
                   });
    }
}  // namespace ompl_mgs_fuzz
