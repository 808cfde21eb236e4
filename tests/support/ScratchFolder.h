#pragma once
// A folder for the files one test process writes (meshes, scenes), under the build folder and named after
// the process: two processes of the same test executable (ctest beside a manual run, two scripts) write and
// read their own copies. Before, they shared one path, and one could read a cube.stl the other had just
// truncated for rewriting ("File is empty").

#include <unistd.h>

#include <filesystem>
#include <string>

namespace ompl_mgs::test
{
    /// OMPL_MGS_BINARY_DIR/test_scratch/NAME_PID, made if missing (OMPL_MGS_BINARY_DIR: the test target's).
    inline std::string scratchFolder(const std::string& name)
    {
        const std::filesystem::path folder = std::filesystem::path(OMPL_MGS_BINARY_DIR) / "test_scratch" /
                                             (name + "_" + std::to_string(::getpid()));
        std::filesystem::create_directories(folder);
        return folder.string();
    }
}  // namespace ompl_mgs::test
