// Log folder (atomic commit, resume detection, left-over temporaries) and the progress line.

#include <ompl_mgs/benchmark/LogStore.h>
#include <ompl_mgs/benchmark/ProgressReporter.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace ompl_mgs;
namespace fs = std::filesystem;

TEST_CASE("a log appears only when committed; resume sees committed logs only")
{
    const fs::path dir = fs::temp_directory_path() / ("mgs_bench_logs_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    {
        const LogStore store(dir.string());
        CHECK(fs::is_directory(dir / "logs"));
        CHECK_FALSE(store.has("shelf_0001"));
        std::ofstream(store.temporaryPath("shelf_0001")) << "half a log";
        CHECK_FALSE(store.has("shelf_0001"));
        CHECK(store.logs().empty());
        store.commit("shelf_0001");
        CHECK(store.has("shelf_0001"));
        CHECK_FALSE(fs::exists(store.temporaryPath("shelf_0001")));
        CHECK(store.logPath("shelf_0001") == (dir / "logs" / "shelf_0001.log").string());

        std::ofstream(store.temporaryPath("shelf_0002")) << "interrupted";
        std::ofstream(store.temporaryPath("bin_0001")) << "interrupted";
        std::ofstream(dir / "logs" / "notes.txt") << "not a log";
        CHECK(store.removeTemporaries() == 2);
        CHECK_FALSE(fs::exists(store.temporaryPath("shelf_0002")));
        std::ofstream(store.temporaryPath("bin_0001")) << "done";
        store.commit("bin_0001");
        CHECK(store.logs() ==
              std::vector<std::string>{store.logPath("bin_0001"), store.logPath("shelf_0001")});
        CHECK_THROWS_AS(store.commit("never_written"), std::runtime_error);
    }
    fs::remove_all(dir);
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
