#include <ompl_mgs/InputError.h>
#include <ompl_mgs/robot/PackageResolver.h>

#include <cstdlib>
#include <filesystem>

namespace fs = std::filesystem;

namespace ompl_mgs
{
    void PackageResolver::addPackage(const std::string& name, const std::string& dir)
    {
        if (name.empty())
            throw InputError("--package", "empty package name in '" + name + "=" + dir + "'");
        packages_.emplace_back(name, dir);
    }

    void PackageResolver::useRosPackagePath(bool use)
    {
        useRosPackagePath_ = use;
    }

    std::vector<std::string> PackageResolver::candidateDirectories(const std::string& name) const
    {
        std::vector<std::string> dirs;
        for (const auto& [packageName, dir] : packages_)
            if (packageName == name)
                dirs.push_back(dir);
        if (!useRosPackagePath_)
            return dirs;
        const char* env = std::getenv("ROS_PACKAGE_PATH");
        if (env == nullptr)
            return dirs;
        const std::string path(env);
        std::size_t start = 0;
        while (start <= path.size())
        {
            std::size_t end = path.find(':', start);
            if (end == std::string::npos)
                end = path.size();
            const std::string root = path.substr(start, end - start);
            if (!root.empty())
            {
                // A root may be the package itself or a folder holding packages.
                if (fs::path(root).filename() == name || fs::path(root).parent_path().filename() == name)
                    dirs.push_back(root);
                dirs.push_back((fs::path(root) / name).string());
            }
            start = end + 1;
        }
        return dirs;
    }

    std::string PackageResolver::packageDirectory(const std::string& name) const
    {
        for (const std::string& dir : candidateDirectories(name))
        {
            std::error_code ec;
            if (fs::is_directory(dir, ec))
                return dir;
        }
        return "";
    }

    std::string PackageResolver::resolve(const std::string& uri, const std::string& baseDir,
                                         const std::string& where) const
    {
        static const std::string packagePrefix = "package://";
        static const std::string filePrefix = "file://";
        fs::path path;
        if (uri.compare(0, packagePrefix.size(), packagePrefix) == 0)
        {
            const std::string rest = uri.substr(packagePrefix.size());
            const std::size_t slash = rest.find('/');
            const std::string name = rest.substr(0, slash);
            const std::string relative = slash == std::string::npos ? "" : rest.substr(slash + 1);
            if (name.empty())
                throw InputError(where, "'" + uri + "' names no package");
            // package://NAME/../.. would reach files outside the package: a typo, or a description that only
            // works from one checkout.
            const fs::path inside = fs::path(relative).lexically_normal();
            if (inside.is_absolute() || (!inside.empty() && *inside.begin() == ".."))
                throw InputError(where, "'" + uri + "' leaves the folder of package '" + name + "'");
            const std::string dir = packageDirectory(name);
            if (dir.empty())
            {
                std::string searched;
                for (const std::string& d : candidateDirectories(name))
                    searched += (searched.empty() ? "" : ", ") + d;
                if (searched.empty())
                    searched = "no --package " + name + "=DIR given" +
                               (useRosPackagePath_ ? " and ROS_PACKAGE_PATH has no such package" : "");
                throw InputError(where, "package '" + name + "' not found (searched: " + searched + ")");
            }
            path = fs::path(dir) / relative;
        }
        else if (uri.compare(0, filePrefix.size(), filePrefix) == 0)
            path = uri.substr(filePrefix.size());
        else if (fs::path(uri).is_absolute())
            path = uri;
        else if (const std::size_t scheme = uri.find("://"); scheme != std::string::npos)
            throw InputError(where, "'" + uri + "': unsupported URI scheme '" + uri.substr(0, scheme) +
                                        "' (package://, file:// and paths are)");
        else
            path = fs::path(baseDir.empty() ? "." : baseDir) / uri;

        std::error_code ec;
        if (uri.empty() || !fs::is_regular_file(path, ec))
            throw InputError(where, "file not found: " + path.string());
        return path.lexically_normal().string();
    }
}  // namespace ompl_mgs
