#pragma once
// OMPL's own post-processing: ompl_benchmark_statistics turns the logs into its SQLite database (-d) and,
// with -p, into a PDF of plots next to it (DB with the .pdf suffix). Debian's script must run under
// /usr/bin/python3 (its matplotlib), whatever python3 is first on PATH.
//
// The script writes its database as it goes, so it writes to DB's ".partial" sibling (results.partial.db and
// results.partial.pdf), renamed into place only when it succeeded: an interrupted or failed run leaves the
// previous database as it was. It runs with a time limit (on a log it cannot parse it may never return; the
// logs are verified first, the limit is the backstop) and in a process group of its own, to which SIGINT,
// SIGTERM and SIGHUP sent to us are forwarded: an interrupted mgs_benchmark leaves no script writing behind.

#include <string>
#include <vector>

namespace ompl_mgs
{
    struct StatisticsTool
    {
        std::string python{"/usr/bin/python3"};
        std::string script{"/usr/bin/ompl_benchmark_statistics"};
    };

    struct StatisticsOutcome
    {
        /// The script's exit status: 0 = done; 127 = could not be started; 128 + N = ended by signal N.
        int status{0};
        bool timedOut{false};  ///< it ran past the time limit and was stopped
        int interrupt{0};      ///< the signal we received and forwarded while it ran (0: none)

        bool succeeded() const { return status == 0 && !timedOut && interrupt == 0; }
    };

    /// Seconds ompl_benchmark_statistics may take by default: 5 minutes, and 2 s more per log (its plots take
    /// about a second per log on our machines).
    double defaultStatisticsTimeLimit(std::size_t logCount);

    /// Runs `python script LOGS... -d database [-p]`, its output going to outputLog, for at most timeLimit
    /// seconds (see above). The database (and plots) replace the old ones only when it succeeded.
    StatisticsOutcome makeStatisticsDatabase(const std::vector<std::string>& logs,
                                             const std::string& database, bool plots,
                                             const std::string& outputLog, double timeLimit,
                                             const StatisticsTool& tool = StatisticsTool());
}  // namespace ompl_mgs
