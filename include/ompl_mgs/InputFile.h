#pragma once
// Reading a user's input file (scene, request, benchmark configuration) whole, with the checks that keep a
// wrong path from hanging or eating memory: only regular files (a folder, /dev/zero or a pipe is refused),
// and at most a size no real file of ours comes near.

#include <ompl_mgs/InputError.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace ompl_mgs
{
    /// 32 MiB: the largest scene we ship is 13 kB; a scene with large inline meshes stays far below.
    constexpr std::uintmax_t MAX_INPUT_FILE_BYTES = std::uintmax_t(32) << 20;

    /// The content of path. @throws InputError(path, ...) when it is missing, not a regular file, larger than
    /// maxBytes or unreadable; kind names the file in messages ("scene file", "benchmark configuration").
    inline std::string readInputFile(const std::string& path, const std::string& kind,
                                     std::uintmax_t maxBytes = MAX_INPUT_FILE_BYTES)
    {
        namespace fs = std::filesystem;
        std::error_code ec;
        const fs::file_status status = fs::status(path, ec);
        if (path.empty())
            throw InputError(kind, "empty file name");
        if (!fs::exists(status))
            throw InputError(path, "cannot open file: no such " + kind);
        if (fs::is_directory(status))
            throw InputError(path, "is a folder, not a " + kind);
        if (!fs::is_regular_file(status))
            throw InputError(path, "is not a regular file (a device, pipe or socket), not a " + kind);
        const std::uintmax_t size = fs::file_size(path, ec);
        if (ec)
            throw InputError(path, "cannot read the " + kind + ": " + ec.message());
        if (size > maxBytes)
            throw InputError(path, "the " + kind + " has " + std::to_string(size) + " bytes, more than the " +
                                       std::to_string(maxBytes >> 20) + " MiB an input file may have");
        std::ifstream in(path, std::ios::binary);
        if (!in)
            throw InputError(path, "cannot open file: " + std::string(std::strerror(errno)));
        std::string text(static_cast<std::size_t>(size), '\0');
        in.read(text.data(), static_cast<std::streamsize>(size));
        // A file that grew since: read no more than the limit allows, and say so when it is over.
        text.resize(static_cast<std::size_t>(in.gcount()));
        if (in.peek() != std::char_traits<char>::eof())
            throw InputError(path, "the " + kind + " changed while it was read");
        if (in.bad())
            throw InputError(path, "cannot read the " + kind);
        return text;
    }
}  // namespace ompl_mgs
