#pragma once
// The folder of OMPL benchmark logs, one per query: DIR/logs/<experiment>.log. A log appears only complete
// (written to a temporary file beside it, then renamed), so an interrupted benchmark keeps every finished
// query and a rerun can skip them; shards run elsewhere merge by copying their logs into one folder.

#include <string>
#include <vector>

namespace ompl_mgs
{
    class LogStore
    {
      public:
        /// Creates outputDir/logs when missing. @throws InputError when it cannot
        explicit LogStore(const std::string& outputDir);

        const std::string& folder() const { return folder_; }
        std::string logPath(const std::string& experiment) const;
        /// Where a log is written before commit() renames it into place.
        std::string temporaryPath(const std::string& experiment) const;

        /// A finished log exists for the experiment.
        bool has(const std::string& experiment) const;
        /// Moves the temporary log into place (atomically, on one file system). @throws std::runtime_error
        void commit(const std::string& experiment) const;
        /// Deletes temporaries left by an interrupted run; returns how many.
        unsigned int removeTemporaries() const;

        /// Every finished log, sorted by file name.
        std::vector<std::string> logs() const;

      private:
        std::string folder_;
    };
}  // namespace ompl_mgs
