#include <fcntl.h>
#include <ompl_mgs/benchmark/StatisticsDatabase.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

extern char** environ;

namespace fs = std::filesystem;

namespace ompl_mgs
{
    namespace
    {
        // The running script's process group and the signal we forwarded to it: a signal handler can reach
        // nothing else. Set only while makeStatisticsDatabase waits for the script.
        std::atomic<pid_t> childGroup{0};
        std::atomic<int> forwardedSignal{0};

        void forward(int signal)
        {
            const pid_t group = childGroup.load();
            if (group > 0)
                ::kill(-group, signal);
            forwardedSignal.store(signal);
        }

        /// Installs forward() for the interrupting signals while alive; the previous handlers after.
        class ForwardSignals
        {
          public:
            ForwardSignals()
            {
                struct sigaction action
                {
                };
                action.sa_handler = forward;
                sigemptyset(&action.sa_mask);
                for (std::size_t i = 0; i < count; ++i)
                {
                    ::sigaction(signals[i], &action, &previous_[i]);
                    // A signal we were started ignoring (a background job of a script) stays ignored.
                    if (previous_[i].sa_handler == SIG_IGN)
                        ::sigaction(signals[i], &previous_[i], nullptr);
                }
            }
            ~ForwardSignals()
            {
                for (std::size_t i = 0; i < count; ++i)
                    ::sigaction(signals[i], &previous_[i], nullptr);
            }
            ForwardSignals(const ForwardSignals&) = delete;
            ForwardSignals& operator=(const ForwardSignals&) = delete;

            static constexpr int signals[] = {SIGINT, SIGTERM, SIGHUP};
            static constexpr std::size_t count = sizeof(signals) / sizeof(signals[0]);

          private:
            struct sigaction previous_[count];
        };

        /// DIR/NAME.partial.EXT for DIR/NAME.EXT (the script derives the PDF name from the database's).
        fs::path partialOf(const fs::path& path, const std::string& extension)
        {
            return path.parent_path() / (path.stem().string() + ".partial" + extension);
        }

        int exitStatus(int status)
        {
            return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        }

        /// Waits for pid; after `limit` stops its group (TERM, then KILL after 5 s). Returns the status.
        int waitWithLimit(pid_t pid, std::chrono::steady_clock::time_point limit, bool& timedOut)
        {
            int status = 0;
            bool terminated = false;
            auto killAt = std::chrono::steady_clock::time_point::max();
            for (;;)
            {
                const pid_t done = ::waitpid(pid, &status, WNOHANG);
                if (done == pid)
                    return exitStatus(status);
                if (done < 0 && errno != EINTR)
                    return 127;
                const auto now = std::chrono::steady_clock::now();
                if (!terminated && now >= limit)
                {
                    timedOut = true;
                    terminated = true;
                    ::kill(-pid, SIGTERM);
                    killAt = now + std::chrono::seconds(5);
                }
                if (now >= killAt)
                {
                    ::kill(-pid, SIGKILL);
                    killAt = std::chrono::steady_clock::time_point::max();
                }
                std::this_thread::sleep_for(std::chrono::milliseconds(20));
            }
        }
    }  // namespace

    double defaultStatisticsTimeLimit(std::size_t logCount)
    {
        return 300.0 + 2.0 * static_cast<double>(logCount);
    }

    StatisticsOutcome makeStatisticsDatabase(const std::vector<std::string>& logs,
                                             const std::string& database, bool plots,
                                             const std::string& outputLog, double timeLimit,
                                             const StatisticsTool& tool)
    {
        const fs::path partialDatabase = partialOf(database, fs::path(database).extension().string());
        const fs::path partialPlots = partialOf(database, ".pdf");
        std::error_code ec;
        fs::remove(partialDatabase, ec);
        fs::remove(partialPlots, ec);

        // Arguments passed as they are (no shell), so paths with spaces need no quoting.
        std::vector<std::string> args{tool.python, tool.script};
        args.insert(args.end(), logs.begin(), logs.end());
        args.push_back("-d");
        args.push_back(partialDatabase.string());
        if (plots)
            args.push_back("-p");
        std::vector<char*> argv;
        for (std::string& a : args)
            argv.push_back(a.data());
        argv.push_back(nullptr);

        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
        posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, outputLog.c_str(),
                                         O_WRONLY | O_CREAT | O_TRUNC, 0644);
        posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
        // Its own process group (terminal signals reach only us, and we forward them once), default signal
        // handling, nothing blocked.
        posix_spawnattr_t attributes;
        posix_spawnattr_init(&attributes);
        posix_spawnattr_setpgroup(&attributes, 0);
        sigset_t none, interrupting;
        sigemptyset(&none);
        sigemptyset(&interrupting);
        for (int s : ForwardSignals::signals)
            sigaddset(&interrupting, s);
        posix_spawnattr_setsigmask(&attributes, &none);
        posix_spawnattr_setsigdefault(&attributes, &interrupting);
        posix_spawnattr_setflags(&attributes,
                                 POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);

        StatisticsOutcome outcome;
        forwardedSignal.store(0);
        {
            const ForwardSignals forwarding;
            // A signal between the spawn and childGroup being set would reach neither: hold them until then.
            sigset_t before;
            ::sigprocmask(SIG_BLOCK, &interrupting, &before);
            pid_t pid = 0;
            const int started =
                posix_spawn(&pid, tool.python.c_str(), &actions, &attributes, argv.data(), environ);
            if (started == 0)
                childGroup.store(pid);
            ::sigprocmask(SIG_SETMASK, &before, nullptr);
            posix_spawn_file_actions_destroy(&actions);
            posix_spawnattr_destroy(&attributes);
            if (started != 0)
            {
                outcome.status = 127;
                return outcome;
            }
            // A time limit beyond the clock's range is none.
            const double seconds = std::min(timeLimit, 1e9);
            const auto limit = std::chrono::steady_clock::now() +
                               std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                   std::chrono::duration<double>(seconds));
            outcome.status = waitWithLimit(pid, limit, outcome.timedOut);
            childGroup.store(0);
        }
        outcome.interrupt = forwardedSignal.load();

        if (outcome.succeeded())
        {
            fs::rename(partialDatabase, database, ec);
            if (ec)
                outcome.status = 1;
            if (plots && fs::exists(partialPlots))
                fs::rename(partialPlots, fs::path(database).replace_extension(".pdf"), ec);
        }
        else
        {
            fs::remove(partialDatabase, ec);
            fs::remove(partialPlots, ec);
        }
        return outcome;
    }
}  // namespace ompl_mgs
