#include <ompl_mgs/InputError.h>
#include <ompl_mgs/benchmark/LogStore.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace fs = std::filesystem;

namespace ompl_mgs
{
    namespace
    {
        const char* const TEMPORARY_SUFFIX = ".log.partial";
        bool endsWith(const std::string& s, const std::string& suffix)
        {
            return s.size() >= suffix.size() &&
                   s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
        }
    }  // namespace

    LogStore::LogStore(const std::string& outputDir) : folder_((fs::path(outputDir) / "logs").string())
    {
        std::error_code ec;
        fs::create_directories(folder_, ec);
        if (ec || !fs::is_directory(folder_))
            throw InputError(outputDir, "cannot create the log folder '" + folder_ + "': " + ec.message());
    }

    std::string LogStore::logPath(const std::string& experiment) const
    {
        return (fs::path(folder_) / (experiment + ".log")).string();
    }

    std::string LogStore::temporaryPath(const std::string& experiment) const
    {
        return (fs::path(folder_) / (experiment + TEMPORARY_SUFFIX)).string();
    }

    bool LogStore::has(const std::string& experiment) const
    {
        return fs::is_regular_file(logPath(experiment));
    }

    void LogStore::commit(const std::string& experiment) const
    {
        std::error_code ec;
        fs::rename(temporaryPath(experiment), logPath(experiment), ec);
        if (ec)
            throw std::runtime_error("cannot move the log of " + experiment + " into place: " + ec.message());
    }

    unsigned int LogStore::removeTemporaries() const
    {
        std::vector<fs::path> stale;
        for (const fs::directory_entry& e : fs::directory_iterator(folder_))
            if (endsWith(e.path().filename().string(), TEMPORARY_SUFFIX))
                stale.push_back(e.path());
        for (const fs::path& p : stale)
            fs::remove(p);
        return static_cast<unsigned int>(stale.size());
    }

    std::vector<std::string> LogStore::logs() const
    {
        std::vector<std::string> found;
        for (const fs::directory_entry& e : fs::directory_iterator(folder_))
            if (e.is_regular_file() && e.path().extension() == ".log")
                found.push_back(e.path().string());
        std::sort(found.begin(), found.end());
        return found;
    }
}  // namespace ompl_mgs
