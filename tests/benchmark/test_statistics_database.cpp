// The statistics step: ompl_benchmark_statistics (here a stand-in shell script) within a time limit, its
// database replacing the old one only on success, and SIGINT forwarded to it.

#include <ompl_mgs/benchmark/StatisticsDatabase.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

using namespace ompl_mgs;
namespace fs = std::filesystem;

namespace
{
    struct Folder
    {
        fs::path dir = fs::temp_directory_path() / ("mgs_statistics_" + std::to_string(::getpid()));
        Folder()
        {
            fs::remove_all(dir);
            fs::create_directories(dir);
        }
        ~Folder() { fs::remove_all(dir); }

        /// A stand-in for ompl_benchmark_statistics, run as `sh script LOGS... -d DB [-p]`; $pidfile names
        /// the file it writes its pid to, $db the database argument.
        StatisticsTool script(const std::string& body) const
        {
            const std::string path = (dir / "statistics.sh").string();
            std::ofstream(path) << "pidfile='" << (dir / "child.pid").string() << "'\n"
                                << "echo $$ > \"$pidfile.tmp\" && mv \"$pidfile.tmp\" \"$pidfile\"\n"
                                << "while [ $# -gt 0 ]; do [ \"$1\" = -d ] && db=$2; shift; done\n"
                                << body << "\n";
            return StatisticsTool{"/bin/sh", path};
        }

        pid_t childPid() const
        {
            std::ifstream in(dir / "child.pid");
            pid_t pid = 0;
            in >> pid;
            return pid;
        }

        std::string read(const std::string& name) const
        {
            std::ifstream in(dir / name);
            std::stringstream text;
            text << in.rdbuf();
            return text.str();
        }
    };

    bool alive(pid_t pid)
    {
        return pid > 0 && ::kill(pid, 0) == 0;
    }
}  // namespace

TEST_CASE("statistics: the database and plots replace the old ones only when the script succeeds")
{
    Folder f;
    const std::string db = (f.dir / "results.db").string();
    std::ofstream(db) << "old";
    const StatisticsTool ok = f.script("echo new > \"$db\"; echo plot > \"${db%.db}.pdf\"");
    StatisticsOutcome outcome =
        makeStatisticsDatabase({"a.log"}, db, true, (f.dir / "out.log").string(), 10, ok);
    CHECK(outcome.succeeded());
    CHECK(f.read("results.db") == "new\n");
    CHECK(f.read("results.pdf") == "plot\n");
    CHECK_FALSE(fs::exists(f.dir / "results.partial.db"));

    const StatisticsTool failing = f.script("echo half > \"$db\"; exit 3");
    outcome = makeStatisticsDatabase({"a.log"}, db, true, (f.dir / "out.log").string(), 10, failing);
    CHECK(outcome.status == 3);
    CHECK_FALSE(outcome.succeeded());
    CHECK(f.read("results.db") == "new\n");  // the old database stays
    CHECK_FALSE(fs::exists(f.dir / "results.partial.db"));
}

TEST_CASE("statistics: a script that never returns is stopped at the time limit")
{
    Folder f;
    const StatisticsTool hanging = f.script("sleep 600");
    const auto started = std::chrono::steady_clock::now();
    const StatisticsOutcome outcome = makeStatisticsDatabase(
        {"a.log"}, (f.dir / "results.db").string(), false, (f.dir / "out.log").string(), 0.5, hanging);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    CHECK(outcome.timedOut);
    CHECK_FALSE(outcome.succeeded());
    CHECK(seconds < 10.0);
    CHECK_FALSE(alive(f.childPid()));
    CHECK_FALSE(fs::exists(f.dir / "results.db"));
}

TEST_CASE("statistics: SIGINT to us reaches the script, which stops; we report the interruption")
{
    Folder f;
    // The script notes the signal and ends, as Python's KeyboardInterrupt would.
    const StatisticsTool interruptible =
        f.script("trap 'echo interrupted > \"" + (f.dir / "marker").string() +
                 "\"; exit 130' INT\n"
                 "i=0; while [ $i -lt 600 ]; do sleep 0.1; i=$((i+1)); done");
    // In a child process, so that the signal is sent to a process of its own.
    const pid_t runner = ::fork();
    REQUIRE(runner >= 0);
    if (runner == 0)
    {
        const StatisticsOutcome outcome =
            makeStatisticsDatabase({"a.log"}, (f.dir / "results.db").string(), false,
                                   (f.dir / "out.log").string(), 60, interruptible);
        ::_exit(outcome.interrupt == SIGINT && !outcome.succeeded() ? 42 : 1);
    }
    for (int i = 0; i < 200 && f.childPid() == 0; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const pid_t script = f.childPid();
    REQUIRE(script > 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the trap is set
    ::kill(runner, SIGINT);
    int status = 0;
    REQUIRE(::waitpid(runner, &status, 0) == runner);
    CHECK(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 42);
    CHECK(f.read("marker") == "interrupted\n");
    CHECK_FALSE(alive(script));
}
