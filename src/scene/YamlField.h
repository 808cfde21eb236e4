#pragma once
// Private to the scene module: a YAML node together with the file and field path that lead to it, so that
// every error names "file: field.path[3].name". Readers ask for the type they need; anything else throws
// InputError. Missing optional fields and explicit nulls are treated alike.

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <string>
#include <vector>

namespace ompl_mgs
{
    class YamlField
    {
      public:
        YamlField(YAML::Node node, std::string source, std::string path);

        /// Loads a file / parses text. kind names the file in messages ("scene file").
        /// @throws InputError (missing file, not a regular file, too large, malformed YAML)
        static YamlField loadFile(const std::string& path, const std::string& kind);
        static YamlField parseText(const std::string& text, const std::string& source);

        /// True when this is a map holding key with a non-null value. @throws InputError when not a map
        bool has(const char* key) const;
        /// The value under key. @throws InputError when missing or null
        YamlField required(const char* key) const;
        /// The i-th element of a sequence (no check; use size() first).
        YamlField element(std::size_t i) const;
        /// Element count of a sequence (0 for null). @throws InputError when not a sequence
        std::size_t size() const;

        bool isNull() const { return !node_.IsDefined() || node_.IsNull(); }
        bool isMap() const { return node_.IsMap(); }
        bool isSequence() const { return node_.IsSequence(); }
        bool isScalar() const { return node_.IsScalar(); }

        /// A finite number. @throws InputError otherwise (including NaN and inf)
        double number() const;
        /// A whole number. @throws InputError otherwise
        long long integer() const;
        std::string text() const;
        std::vector<double> numbers() const;
        std::vector<std::string> texts() const;

        /// "file: path" (or the file alone at the top level)
        std::string where() const;
        [[noreturn]] void fail(const std::string& problem) const;
        void requireMap() const;

      private:
        YAML::Node node_;
        std::string source_;
        std::string path_;
    };

    /// The shortest decimal text that reads back to exactly value (so written files round-trip bit for bit).
    std::string exactNumberText(double value);
}  // namespace ompl_mgs
