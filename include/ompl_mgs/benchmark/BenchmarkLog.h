#pragma once
// Checks that the text of an OMPL benchmark log is complete, in the grammar ompl_benchmark_statistics reads
// (Benchmark::saveResultsToStream writes it): a truncated or empty log is otherwise skipped by a resumed
// benchmark for good, and makes that script loop for ever (it reads past the end of the file waiting for a
// "|>>>" or a "." line).

#include <string>

namespace ompl_mgs
{
    /// "" when text is a complete log (of experiment, when experiment is not empty), else the first problem,
    /// e.g. "line 57: expected 3 runs, the log ends after 1".
    std::string benchmarkLogProblem(const std::string& text, const std::string& experiment = "");

    /// benchmarkLogProblem of the file at path ("missing" when there is none; a file that cannot be read, is
    /// not a regular file or is larger than 1 GiB is not a complete log either).
    std::string benchmarkLogFileProblem(const std::string& path, const std::string& experiment = "");
}  // namespace ompl_mgs
