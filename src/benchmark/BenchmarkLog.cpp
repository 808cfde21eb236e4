#include <ompl_mgs/InputFile.h>
#include <ompl_mgs/benchmark/BenchmarkLog.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace ompl_mgs
{
    namespace
    {
        /// The lines of a log, read front to back; a problem is thrown as Problem with its line number.
        class LogReader
        {
          public:
            struct Problem : std::runtime_error
            {
                using std::runtime_error::runtime_error;
            };

            explicit LogReader(const std::string& text)
            {
                std::istringstream in(text);
                for (std::string line; std::getline(in, line);)
                    lines_.push_back(line);
                // A log ends with a newline: a last line without one was cut off.
                if (!text.empty() && text.back() != '\n' && !lines_.empty())
                    lines_.back() += '\0';
            }

            bool atEnd() const { return next_ >= lines_.size(); }

            const std::string& peek(const char* expected)
            {
                at_ = next_;
                if (atEnd())
                    fail(std::string("the log ends where ") + expected + " should follow");
                if (lines_[next_].find('\0') != std::string::npos)
                    fail("the last line is cut off (no newline at the end)");
                return lines_[next_];
            }

            const std::string& line(const char* expected)
            {
                const std::string& text = peek(expected);
                ++next_;
                return text;
            }

            /// A line "N <words>" ending with suffix; returns N.
            unsigned long count(const std::string& suffix, const char* expected)
            {
                const std::string& text = line(expected);
                const std::size_t space = text.find(' ');
                const std::string number = text.substr(0, space);
                if (number.empty() || space == std::string::npos ||
                    !std::all_of(number.begin(), number.end(),
                                 [](unsigned char c) { return std::isdigit(c); }) ||
                    number.size() > 9 || !endsWith(text, suffix))
                    fail(std::string("expected ") + expected + ", got '" + text + "'");
                return std::stoul(number);
            }

            /// The next line starts with prefix; returns the rest.
            std::string starting(const std::string& prefix, const char* expected)
            {
                const std::string& text = line(expected);
                if (text.compare(0, prefix.size(), prefix) != 0)
                    fail(std::string("expected ") + expected + ", got '" + text + "'");
                return text.substr(prefix.size());
            }

            bool nextEndsWith(const std::string& suffix)
            {
                return !atEnd() && endsWith(lines_[next_], suffix);
            }

            [[noreturn]] void fail(const std::string& problem) const
            {
                throw Problem("line " + std::to_string(at_ + 1) + ": " + problem);
            }

            static bool endsWith(const std::string& text, const std::string& suffix)
            {
                return text.size() >= suffix.size() &&
                       text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
            }

          private:
            std::vector<std::string> lines_;
            std::size_t next_{0};
            std::size_t at_{0};  ///< the line read or looked at last, for messages
        };

        /// "<<<|" ... "|>>>".
        void block(LogReader& in, const char* what)
        {
            in.starting("<<<|", what);
            while (in.line(what).compare(0, 4, "|>>>") != 0)
            {
            }
        }

        /// count lines "value; value; ...; " of `fields` values each (Benchmark writes "; " after each).
        void runs(LogReader& in, unsigned long count, unsigned long fields)
        {
            for (unsigned long r = 0; r < count; ++r)
            {
                const std::string& text = in.line("a run");
                unsigned long separators = 0;
                for (std::size_t at = text.find("; "); at != std::string::npos; at = text.find("; ", at + 2))
                    ++separators;
                if (separators != fields || !LogReader::endsWith(text, "; "))
                    in.fail("run " + std::to_string(r + 1) + " has " + std::to_string(separators) +
                            " values, expected " + std::to_string(fields));
            }
        }

        void planner(LogReader& in)
        {
            if (in.line("a planner name").empty())
                in.fail("empty planner name");
            const unsigned long common = in.count(" common properties", "'N common properties'");
            for (unsigned long i = 0; i < common; ++i)
                in.line("a common property");
            const unsigned long properties =
                in.count(" properties for each run", "'N properties for each run'");
            for (unsigned long i = 0; i < properties; ++i)
                if (in.line("a run property").find(' ') == std::string::npos)
                    in.fail("a run property needs a name and a type");
            runs(in, in.count(" runs", "'N runs'"), properties);
            if (in.peek("'.' or progress properties") == ".")
            {
                in.line(".");
                return;
            }
            const unsigned long progress =
                in.count(" progress properties for each run", "'N progress properties for each run'");
            for (unsigned long i = 0; i < progress; ++i)
                in.line("a progress property");
            const unsigned long series = in.count(" runs", "'N runs' of progress");
            for (unsigned long r = 0; r < series; ++r)
                in.line("a run's progress");
            if (in.line("'.'") != ".")
                in.fail("expected '.' after the planner's progress data");
        }
    }  // namespace

    std::string benchmarkLogProblem(const std::string& text, const std::string& experiment)
    {
        if (text.empty())
            return "the log is empty";
        LogReader in(text);
        try
        {
            if (in.line("the version line").find(" version") == std::string::npos)
                in.fail("expected 'OMPL version ...' first");
            const std::string name = in.starting("Experiment ", "'Experiment NAME'");
            if (!experiment.empty() && name != experiment)
                in.fail("the log is of experiment '" + name + "', not '" + experiment + "'");
            if (in.nextEndsWith(" experiment properties"))
                for (unsigned long i = in.count(" experiment properties", "experiment properties"); i > 0;
                     --i)
                    if (in.line("an experiment property").find(" = ") == std::string::npos)
                        in.fail("an experiment property needs 'NAME TYPE = VALUE'");
            in.starting("Running on ", "'Running on HOST'");
            in.starting("Starting at ", "'Starting at DATE'");
            block(in, "the set-up block");
            if (in.peek("the random seed").compare(0, 4, "<<<|") == 0)
                block(in, "the machine block");
            if (!LogReader::endsWith(in.line("the random seed"), " is the random seed"))
                in.fail("expected 'SEED is the random seed'");
            if (!LogReader::endsWith(in.line("the time limit"), " seconds per run"))
                in.fail("expected 'T seconds per run'");
            if (!LogReader::endsWith(in.line("the memory limit"), " MB per run"))
                in.fail("expected 'M MB per run'");
            if (in.nextEndsWith(" runs per planner"))
                in.count(" runs per planner", "'N runs per planner'");
            if (!LogReader::endsWith(in.line("the total time"), " seconds spent to collect the data"))
                in.fail("expected 'S seconds spent to collect the data'");
            if (in.nextEndsWith(" enum type") || in.nextEndsWith(" enum types"))
            {
                const std::string& enums = in.peek("enum types");
                for (unsigned long i = in.count(
                         LogReader::endsWith(enums, "s") ? " enum types" : " enum type", "'N enum types'");
                     i > 0; --i)
                    if (in.line("an enum type").find('|') == std::string::npos)
                        in.fail("an enum type needs 'NAME|VALUE|...'");
            }
            const unsigned long planners = in.count(" planners", "'N planners'");
            for (unsigned long p = 0; p < planners; ++p)
                planner(in);
            while (!in.atEnd())
                if (in.line("the end").find_first_not_of(" \t\r") != std::string::npos)
                    in.fail("unexpected text after the last planner");
        }
        catch (const LogReader::Problem& e)
        {
            return e.what();
        }
        return "";
    }

    std::string benchmarkLogFileProblem(const std::string& path, const std::string& experiment)
    {
        std::error_code ec;
        if (!std::filesystem::exists(path, ec))
            return "missing";
        try
        {
            return benchmarkLogProblem(readInputFile(path, "benchmark log", std::uintmax_t(1) << 30),
                                       experiment);
        }
        catch (const InputError& e)
        {
            return e.problem();
        }
    }
}  // namespace ompl_mgs
