#include <fcntl.h>
#include <ompl_mgs/benchmark/StatisticsDatabase.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace ompl_mgs
{
    int makeStatisticsDatabase(const std::vector<std::string>& logs, const std::string& database, bool plots,
                               const std::string& outputLog, const StatisticsTool& tool)
    {
        // Arguments passed as they are (no shell), so paths with spaces need no quoting.
        std::vector<std::string> args{tool.python, tool.script};
        args.insert(args.end(), logs.begin(), logs.end());
        args.push_back("-d");
        args.push_back(database);
        if (plots)
            args.push_back("-p");
        std::vector<char*> argv;
        for (std::string& a : args)
            argv.push_back(a.data());
        argv.push_back(nullptr);

        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, outputLog.c_str(),
                                         O_WRONLY | O_CREAT | O_TRUNC, 0644);
        posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
        pid_t pid = 0;
        const int started = posix_spawn(&pid, tool.python.c_str(), &actions, nullptr, argv.data(), environ);
        posix_spawn_file_actions_destroy(&actions);
        if (started != 0)
            return 127;
        int status = 0;
        if (waitpid(pid, &status, 0) < 0)
            return 127;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }
}  // namespace ompl_mgs
