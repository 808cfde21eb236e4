#pragma once
// The folder of OMPL benchmark logs, one per query: DIR/logs/<experiment>.log. A log either is complete or
// does not exist: it is written to a temporary file beside it (write, flush, fsync, checked at every step),
// verified (BenchmarkLog.h), then renamed into place and the folder synced; a full disk fails the benchmark
// instead of leaving a truncated log that a rerun would skip. Resuming verifies a log before skipping its
// query. The store also holds the output folder's lock: two benchmarks writing into one folder would both
// run every query and delete each other's temporary files.

#include <string>
#include <vector>

namespace ompl_mgs
{
    class LogStore
    {
      public:
        /// Creates outputDir/logs when missing, checks that outputDir and the log folder can be written, and
        /// takes the lock outputDir/.mgs_benchmark.lock until destroyed. @throws InputError(outputDir, ...)
        /// when a folder cannot be made or written, or another process holds the lock (its pid is named)
        explicit LogStore(const std::string& outputDir);
        ~LogStore();
        LogStore(const LogStore&) = delete;
        LogStore& operator=(const LogStore&) = delete;

        const std::string& folder() const { return folder_; }
        std::string logPath(const std::string& experiment) const;
        /// Where a log is written before it is renamed into place.
        std::string temporaryPath(const std::string& experiment) const;

        /// "" when experiment's log exists and is complete; "missing" when there is none; else what is wrong
        /// with it ("line 57: ...").
        std::string problem(const std::string& experiment) const;
        /// A complete log exists for the experiment.
        bool has(const std::string& experiment) const { return problem(experiment).empty(); }

        /// Writes text as experiment's log (see above). @throws std::runtime_error naming the file and the
        /// system's reason (the temporary file is removed, no log appears)
        void write(const std::string& experiment, const std::string& text) const;

        /// Moves a log file that is not complete out of the way, to <file>.invalid (-2, -3, ... when taken),
        /// so that its query runs again and what it held stays for inspection. Returns the new path.
        /// @throws std::runtime_error when it cannot
        std::string setAside(const std::string& logFile) const;

        /// Deletes temporaries left by an interrupted run; returns how many.
        unsigned int removeTemporaries() const;

        /// Every file named *.log, sorted by file name (complete or not: see problem()).
        std::vector<std::string> logs() const;

      private:
        std::string folder_;
        int lockFd_{-1};
    };
}  // namespace ompl_mgs
