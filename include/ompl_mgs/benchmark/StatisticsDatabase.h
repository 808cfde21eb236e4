#pragma once
// OMPL's own post-processing: ompl_benchmark_statistics turns the logs into its SQLite database (-d) and,
// with -p, into a PDF of plots next to it (DB with the .pdf suffix). Debian's script must run under
// /usr/bin/python3 (its matplotlib), whatever python3 is first on PATH.

#include <string>
#include <vector>

namespace ompl_mgs
{
    struct StatisticsTool
    {
        std::string python{"/usr/bin/python3"};
        std::string script{"/usr/bin/ompl_benchmark_statistics"};
    };

    /// Runs `python script LOGS... -d database [-p]`, its output going to outputLog. Returns the exit status
    /// (127 when it could not be started). The database is made anew from the logs.
    int makeStatisticsDatabase(const std::vector<std::string>& logs, const std::string& database, bool plots,
                               const std::string& outputLog, const StatisticsTool& tool = StatisticsTool());
}  // namespace ompl_mgs
