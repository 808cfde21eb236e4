#include <fcntl.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/benchmark/BenchmarkLog.h>
#include <ompl_mgs/benchmark/LogStore.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace fs = std::filesystem;

namespace ompl_mgs
{
    namespace
    {
        const char* const TEMPORARY_SUFFIX = ".log.partial";
        const char* const LOCK_FILE = ".mgs_benchmark.lock";

        bool endsWith(const std::string& s, const std::string& suffix)
        {
            return s.size() >= suffix.size() &&
                   s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
        }

        std::string systemError()
        {
            return std::strerror(errno);
        }

        /// Fails unless a file can be created in dir (permissions, a read-only mount, a full inode table):
        /// checked before any run, so that no result is computed that could not be kept.
        void checkWritable(const std::string& dir, const std::string& where)
        {
            const std::string probe =
                (fs::path(dir) / (".mgs_benchmark.write-test." + std::to_string(::getpid()))).string();
            const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
            if (fd < 0)
                throw InputError(where, "cannot write into '" + dir + "': " + systemError());
            ::close(fd);
            ::unlink(probe.c_str());
        }

        /// write() until all is written, or -1.
        bool writeAll(int fd, const std::string& text)
        {
            std::size_t done = 0;
            while (done < text.size())
            {
                const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
                if (n < 0 && errno == EINTR)
                    continue;
                if (n <= 0)
                    return false;
                done += static_cast<std::size_t>(n);
            }
            return true;
        }

        void syncFolder(const std::string& dir)
        {
            const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
            if (fd < 0)
                throw std::runtime_error("cannot open the log folder '" + dir +
                                         "' to sync it: " + systemError());
            const bool synced = ::fsync(fd) == 0;
            const std::string reason = synced ? "" : systemError();
            ::close(fd);
            if (!synced)
                throw std::runtime_error("cannot sync the log folder '" + dir + "': " + reason);
        }
    }  // namespace

    LogStore::LogStore(const std::string& outputDir) : folder_((fs::path(outputDir) / "logs").string())
    {
        std::error_code ec;
        fs::create_directories(folder_, ec);
        if (ec || !fs::is_directory(folder_, ec))
            throw InputError(outputDir, "cannot create the log folder '" + folder_ +
                                            "': " + (ec ? ec.message() : "not a folder"));
        checkWritable(outputDir, outputDir);
        checkWritable(folder_, outputDir);

        const std::string lock = (fs::path(outputDir) / LOCK_FILE).string();
        lockFd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
        if (lockFd_ < 0)
            throw InputError(outputDir, "cannot open the lock file '" + lock + "': " + systemError());
        if (::flock(lockFd_, LOCK_EX | LOCK_NB) != 0)
        {
            const int error = errno;
            char pid[32] = {0};
            const ssize_t n = ::pread(lockFd_, pid, sizeof pid - 1, 0);
            ::close(lockFd_);
            lockFd_ = -1;
            if (error == EWOULDBLOCK)
                throw InputError(outputDir,
                                 "another mgs_benchmark" +
                                     (n > 0 ? " (pid " + std::string(pid, static_cast<std::size_t>(n)) + ")"
                                            : std::string()) +
                                     " is writing into this folder; wait for it or choose another --out");
            throw InputError(outputDir, "cannot lock '" + lock + "': " + std::strerror(error));
        }
        // Our pid, for the message a second run prints (the lock itself is the flock, released at exit).
        const std::string pid = std::to_string(::getpid());
        if (::ftruncate(lockFd_, 0) != 0 || ::pwrite(lockFd_, pid.data(), pid.size(), 0) < 0)
        {
            // The folder was just found writable; an unwritable lock file only loses the pid in a message.
        }
    }

    LogStore::~LogStore()
    {
        if (lockFd_ >= 0)
            ::close(lockFd_);  // releases the flock
    }

    std::string LogStore::logPath(const std::string& experiment) const
    {
        return (fs::path(folder_) / (experiment + ".log")).string();
    }

    std::string LogStore::temporaryPath(const std::string& experiment) const
    {
        return (fs::path(folder_) / (experiment + TEMPORARY_SUFFIX)).string();
    }

    std::string LogStore::problem(const std::string& experiment) const
    {
        return benchmarkLogFileProblem(logPath(experiment), experiment);
    }

    void LogStore::write(const std::string& experiment, const std::string& text) const
    {
        const std::string temporary = temporaryPath(experiment);
        const auto fail = [&](const std::string& what)
        {
            const std::string reason = systemError();
            ::unlink(temporary.c_str());
            throw std::runtime_error("cannot write the log of " + experiment + " to '" + temporary +
                                     "': " + what + ": " + reason);
        };
        // Checked before it is written: a log our own check refuses would be refused on resume.
        const std::string problem = benchmarkLogProblem(text, experiment);
        if (!problem.empty())
            throw std::runtime_error("the log of " + experiment +
                                     " OMPL produced is not complete: " + problem);
        const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
        if (fd < 0)
            fail("open");
        if (!writeAll(fd, text))
        {
            ::close(fd);
            fail("write");
        }
        if (::fsync(fd) != 0)
        {
            ::close(fd);
            fail("fsync");
        }
        if (::close(fd) != 0)
            fail("close");
        // What is on disk now is what will be resumed from: read it back.
        std::ifstream in(temporary, std::ios::binary);
        const std::string back((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        if (back != text)
        {
            errno = EIO;
            fail("reading it back gave " + std::to_string(back.size()) + " of " +
                 std::to_string(text.size()) + " bytes");
        }
        if (::rename(temporary.c_str(), logPath(experiment).c_str()) != 0)
            fail("rename to '" + logPath(experiment) + "'");
        syncFolder(folder_);
    }

    std::string LogStore::setAside(const std::string& logFile) const
    {
        std::string target = logFile + ".invalid";
        for (int k = 2; fs::exists(target); ++k)
            target = logFile + ".invalid-" + std::to_string(k);
        std::error_code ec;
        fs::rename(logFile, target, ec);
        if (ec)
            throw std::runtime_error("cannot move the incomplete log '" + logFile +
                                     "' aside: " + ec.message());
        return target;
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
