#pragma once
// Turns the resource URIs found in URDF files (package://, file://, plain paths) into existing file paths.

#include <map>
#include <string>
#include <vector>

namespace ompl_mgs
{
    /// Resolves package://NAME/rel, file:///abs, absolute and relative paths to an existing file.
    /// Packages given with addPackage() are searched before ROS_PACKAGE_PATH, in the order they were added.
    class PackageResolver
    {
      public:
        /// Declares package NAME to live in DIR (as given on the command line with --package NAME=DIR).
        void addPackage(const std::string& name, const std::string& dir);

        /// Whether to search ROS_PACKAGE_PATH (colon-separated roots holding package folders); default true.
        void useRosPackagePath(bool use);

        /// Returns the path of an existing file. Relative paths are taken relative to baseDir.
        /// Throws InputError(where, "package 'NAME' not found (searched: ...)") or (where, "file not found:
        /// PATH").
        std::string resolve(const std::string& uri, const std::string& baseDir,
                            const std::string& where) const;

        /// Directory of package NAME, or "" when it is not found (explicit packages first, then
        /// ROS_PACKAGE_PATH).
        std::string packageDirectory(const std::string& name) const;

      private:
        /// Every directory where package NAME would be looked for, in search order.
        std::vector<std::string> candidateDirectories(const std::string& name) const;

        std::vector<std::pair<std::string, std::string>> packages_;
        bool useRosPackagePath_{true};
    };
}  // namespace ompl_mgs
