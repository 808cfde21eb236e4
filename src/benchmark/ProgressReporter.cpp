#include <ompl_mgs/benchmark/ProgressReporter.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ompl_mgs
{
    ProgressReporter::ProgressReporter(std::ostream& out, unsigned int total, bool terminal)
        : out_(out), total_(total), terminal_(terminal), start_(std::chrono::steady_clock::now())
    {
    }

    std::string ProgressReporter::formatDuration(double seconds)
    {
        const long s = std::lround(std::max(0.0, seconds));
        char text[32];
        if (s < 60)
            std::snprintf(text, sizeof text, "%lds", s);
        else if (s < 3600)
            std::snprintf(text, sizeof text, "%ldm%02lds", s / 60, s % 60);
        else
            std::snprintf(text, sizeof text, "%ldh%02ldm", s / 3600, (s % 3600) / 60);
        return text;
    }

    double ProgressReporter::estimatedRemaining() const
    {
        if (run_ == 0)
            return 0.0;
        return runSeconds_ / run_ * static_cast<double>(total_ - done_);
    }

    void ProgressReporter::queryDone(const std::string& experiment, double seconds, bool skipped)
    {
        ++done_;
        if (!skipped)
        {
            ++run_;
            runSeconds_ += seconds;
        }
        const double elapsed =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        lastLine_ = "[" + std::to_string(done_) + "/" + std::to_string(total_) + "] " + experiment +
                    (skipped ? " (log exists, skipped)" : " " + formatDuration(seconds)) + ", elapsed " +
                    formatDuration(elapsed) + ", left ~" +
                    (run_ == 0 ? std::string("?") : formatDuration(estimatedRemaining()));
        if (terminal_)
            out_ << "\r\033[K" << lastLine_ << std::flush;
        else
            out_ << lastLine_ << std::endl;
    }

    void ProgressReporter::note(const std::string& message)
    {
        if (terminal_)
            out_ << "\r\033[K" << message << '\n' << lastLine_ << std::flush;
        else
            out_ << message << std::endl;
    }

    void ProgressReporter::finish()
    {
        if (terminal_ && done_ > 0)
            out_ << std::endl;
    }
}  // namespace ompl_mgs
