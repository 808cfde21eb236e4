#pragma once
// Progress of a benchmark on a stream (stderr): queries done / total, elapsed time and an estimate of the
// time left from the mean time of the queries run so far. On a terminal one line is rewritten in place;
// otherwise (logs, CI) one line per query.

#include <chrono>
#include <ostream>
#include <string>

namespace ompl_mgs
{
    class ProgressReporter
    {
      public:
        ProgressReporter(std::ostream& out, unsigned int total, bool terminal);

        /// A query has finished after `seconds` (skipped: its log existed, it took no time to speak of).
        void queryDone(const std::string& experiment, double seconds, bool skipped);
        /// A line of its own between the progress lines (on a terminal the progress line is rewritten after).
        void note(const std::string& message);
        /// Ends the in-place line on a terminal.
        void finish();

        /// The line printed after the latest query (for tests).
        const std::string& lastLine() const { return lastLine_; }
        /// Seconds expected for the remaining queries, from the queries actually run (not skipped).
        double estimatedRemaining() const;

        /// Formats seconds as "42s", "3m07s" or "2h05m".
        static std::string formatDuration(double seconds);

      private:
        std::ostream& out_;
        unsigned int total_;
        bool terminal_;
        unsigned int done_{0};
        unsigned int run_{0};
        double runSeconds_{0.0};
        std::chrono::steady_clock::time_point start_;
        std::string lastLine_;
    };
}  // namespace ompl_mgs
