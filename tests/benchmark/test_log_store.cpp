// Log folder (complete logs only, checked on resume, a lock, left-over temporaries), the log check, and
// the progress line.

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/benchmark/BenchmarkLog.h>
#include <ompl_mgs/benchmark/LogStore.h>
#include <ompl_mgs/benchmark/ProgressReporter.h>
#include <ompl_mgs/planners/WAStar.h>
#include <sys/resource.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace ompl_mgs;
namespace fs = std::filesystem;

namespace
{
    /// A real OMPL log: Benchmark on a free unit square, RRTConnect and WAStar (which reports progress
    /// properties), two runs each.
    const std::string& realLog()
    {
        static const std::string text = []
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
            auto space = std::make_shared<ompl::base::RealVectorStateSpace>(2);
            space->setBounds(0.0, 1.0);
            ompl::geometric::SimpleSetup setup(space);
            setup.setStateValidityChecker([](const ompl::base::State*) { return true; });
            ompl::base::ScopedState<> start(space), goal(space);
            start = std::vector<double>{0.1, 0.1};
            goal = std::vector<double>{0.9, 0.8};
            setup.setStartAndGoalStates(start, goal);
            ompl::tools::Benchmark benchmark(setup, "shelf_0001");
            benchmark.addExperimentParameter("scenario", "TEXT", "shelf");
            benchmark.addPlanner(std::make_shared<ompl::geometric::RRTConnect>(setup.getSpaceInformation()));
            benchmark.addPlanner(std::make_shared<WAStar>(setup.getSpaceInformation()));
            ompl::tools::Benchmark::Request request(0.5, 512.0, 2);
            request.displayProgress = false;
            request.saveConsoleOutput = false;
            request.simplify = false;
            benchmark.benchmark(request);
            std::ostringstream out;
            benchmark.saveResultsToStream(out);
            return out.str();
        }();
        return text;
    }

    struct LogFolder
    {
        fs::path dir = fs::temp_directory_path() / ("mgs_bench_logs_" + std::to_string(::getpid()));
        LogFolder() { fs::remove_all(dir); }
        ~LogFolder() { fs::remove_all(dir); }
    };
}  // namespace

TEST_CASE("a complete OMPL log passes the check; every log cut short fails it, naming the line")
{
    const std::string& log = realLog();
    REQUIRE(log.find("progress properties for each run") != std::string::npos);
    CHECK(benchmarkLogProblem(log) == "");
    CHECK(benchmarkLogProblem(log, "shelf_0001") == "");
    CHECK(benchmarkLogProblem(log, "bin_0002") ==
          "line 2: the log is of experiment 'shelf_0001', not 'bin_0002'");
    CHECK(benchmarkLogProblem("") == "the log is empty");
    // Every prefix: what a full disk or a crash leaves behind.
    std::size_t failures = 0;
    for (std::size_t cut = 1; cut < log.size(); ++cut)
        failures += benchmarkLogProblem(log.substr(0, cut)).rfind("line ", 0) == 0 ? 1 : 0;
    CHECK(failures == log.size() - 1);
    // A run line that lost a value, and text after the end.
    const std::size_t runs = log.find(" runs\n");
    REQUIRE(runs != std::string::npos);
    const std::size_t firstRun = log.find('\n', runs) + 1;
    std::string shortRun = log;
    shortRun.erase(firstRun, log.find("; ", firstRun) + 2 - firstRun);
    CHECK(benchmarkLogProblem(shortRun).find("run 1 has") != std::string::npos);
    CHECK(benchmarkLogProblem(log + "more\n").find("unexpected text after the last planner") !=
          std::string::npos);
}

TEST_CASE("a log appears only complete; resume checks it; an incomplete one is set aside")
{
    LogFolder folder;
    const LogStore store(folder.dir.string());
    CHECK(fs::is_directory(folder.dir / "logs"));
    CHECK(store.problem("shelf_0001") == "missing");
    CHECK_FALSE(store.has("shelf_0001"));
    store.write("shelf_0001", realLog());
    CHECK(store.has("shelf_0001"));
    CHECK_FALSE(fs::exists(store.temporaryPath("shelf_0001")));
    CHECK(store.logPath("shelf_0001") == (folder.dir / "logs" / "shelf_0001.log").string());
    // Text that is not a complete log is not written at all.
    CHECK_THROWS_AS(store.write("bin_0001", realLog().substr(0, 1000)), std::runtime_error);
    CHECK_FALSE(fs::exists(store.logPath("bin_0001")));
    CHECK_FALSE(fs::exists(store.temporaryPath("bin_0001")));

    // A truncated log (what the old writer left on a full disk) and an empty one are not complete.
    std::ofstream(store.logPath("bin_0001")) << realLog().substr(0, realLog().size() / 2);
    std::ofstream(store.logPath("bin_0002")).close();
    CHECK(store.problem("bin_0001").rfind("line ", 0) == 0);
    CHECK(store.problem("bin_0002") == "the log is empty");
    CHECK(store.setAside(store.logPath("bin_0001")) == store.logPath("bin_0001") + ".invalid");
    std::ofstream(store.logPath("bin_0001")) << "again";
    CHECK(store.setAside(store.logPath("bin_0001")) == store.logPath("bin_0001") + ".invalid-2");
    CHECK(store.logs() == std::vector<std::string>{store.logPath("bin_0002"), store.logPath("shelf_0001")});

    std::ofstream(store.temporaryPath("shelf_0002")) << "interrupted";
    std::ofstream(store.temporaryPath("bin_0003")) << "interrupted";
    std::ofstream(folder.dir / "logs" / "notes.txt") << "not a log";
    CHECK(store.removeTemporaries() == 2);
    CHECK_FALSE(fs::exists(store.temporaryPath("shelf_0002")));
}

TEST_CASE("a write the disk refuses fails loudly and leaves no log")
{
    LogFolder folder;
    const LogStore store(folder.dir.string());
    // A file size limit makes write() fail with EFBIG where a full disk gives ENOSPC; OMPL's own writer
    // reported neither.
    struct rlimit before
    {
    };
    REQUIRE(::getrlimit(RLIMIT_FSIZE, &before) == 0);
    const auto previous = std::signal(SIGXFSZ, SIG_IGN);
    struct rlimit limit = before;
    limit.rlim_cur = 1024;
    REQUIRE(::setrlimit(RLIMIT_FSIZE, &limit) == 0);
    std::string message;
    try
    {
        store.write("shelf_0001", realLog());
    }
    catch (const std::runtime_error& e)
    {
        message = e.what();
    }
    ::setrlimit(RLIMIT_FSIZE, &before);
    std::signal(SIGXFSZ, previous);
    CHECK(message.find("cannot write the log of shelf_0001") != std::string::npos);
    CHECK(message.find("File too large") != std::string::npos);
    CHECK_FALSE(fs::exists(store.logPath("shelf_0001")));
    CHECK_FALSE(fs::exists(store.temporaryPath("shelf_0001")));
}

TEST_CASE("one output folder, one benchmark: a second store is refused while the first lives")
{
    LogFolder folder;
    {
        const LogStore first(folder.dir.string());
        try
        {
            const LogStore second(folder.dir.string());
            FAIL("no exception");
        }
        catch (const InputError& e)
        {
            CHECK(e.where() == folder.dir.string());
            CHECK(e.problem() == "another mgs_benchmark (pid " + std::to_string(::getpid()) +
                                     ") is writing into this folder; wait for it or choose another --out");
        }
    }
    const LogStore again(folder.dir.string());  // released with the first
    CHECK(again.logs().empty());
}

TEST_CASE("progress: one line per query off a terminal, estimate from the queries run")
{
    std::ostringstream out;
    ProgressReporter progress(out, 4, false);
    progress.queryDone("shelf_0001", 0.0, true);
    CHECK(progress.lastLine().rfind("[1/4] shelf_0001 (log exists, skipped)", 0) == 0);
    CHECK(progress.lastLine().find("left ~?") != std::string::npos);
    progress.queryDone("shelf_0002", 10.0, false);
    CHECK(progress.estimatedRemaining() == 20.0);
    progress.queryDone("shelf_0003", 20.0, false);
    CHECK(progress.estimatedRemaining() == 15.0);
    CHECK(progress.lastLine().rfind("[3/4] shelf_0003 20s", 0) == 0);
    CHECK(progress.lastLine().find("left ~15s") != std::string::npos);
    progress.finish();
    const std::string text = out.str();
    CHECK(std::count(text.begin(), text.end(), '\n') == 3);
    CHECK(text.find('\r') == std::string::npos);

    CHECK(ProgressReporter::formatDuration(42.4) == "42s");
    CHECK(ProgressReporter::formatDuration(187) == "3m07s");
    CHECK(ProgressReporter::formatDuration(7500) == "2h05m");
}

TEST_CASE("progress on a terminal rewrites one line")
{
    std::ostringstream out;
    ProgressReporter progress(out, 2, true);
    progress.queryDone("a_0001", 1.0, false);
    progress.queryDone("a_0002", 1.0, false);
    progress.finish();
    const std::string text = out.str();
    CHECK(std::count(text.begin(), text.end(), '\r') == 2);
    CHECK(std::count(text.begin(), text.end(), '\n') == 1);
}
