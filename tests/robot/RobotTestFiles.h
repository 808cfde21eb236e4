#pragma once
// Helpers of the robot tests: a scratch folder per test and the paths of the shipped robots.

#include <filesystem>
#include <fstream>
#include <string>

namespace ompl_mgs_test
{
    inline std::string robotsDir()
    {
        return std::string(OMPL_MGS_SOURCE_DIR) + "/robots";
    }

    /// An empty folder for one test's files, under the build tree.
    inline std::string scratchDir(const std::string& name)
    {
        const std::filesystem::path dir =
            std::filesystem::path(OMPL_MGS_BINARY_DIR) / "test_scratch" / "robot" / name;
        std::filesystem::remove_all(dir);
        std::filesystem::create_directories(dir);
        return dir.string();
    }

    inline std::string writeFile(const std::string& dir, const std::string& name, const std::string& text)
    {
        const std::string path = dir + "/" + name;
        std::filesystem::create_directories(std::filesystem::path(path).parent_path());
        std::ofstream out(path, std::ios::binary);
        out << text;
        return path;
    }

    /// A robot description around the given links and joints XML.
    inline std::string urdf(const std::string& body, const std::string& name = "test_robot")
    {
        return "<?xml version=\"1.0\"?>\n<robot name=\"" + name + "\">\n" + body + "\n</robot>\n";
    }
}  // namespace ompl_mgs_test
