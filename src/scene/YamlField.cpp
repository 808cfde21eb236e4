#include "YamlField.h"

#include <ompl_mgs/InputError.h>
#include <ompl_mgs/InputFile.h>
#include <ompl_mgs/Utf8.h>
#include <ompl_mgs/YamlAliases.h>

#include <charconv>
#include <cmath>
#include <utility>

namespace ompl_mgs
{
    namespace
    {
        std::string describe(const YAML::Node& node)
        {
            if (!node.IsDefined() || node.IsNull())
                return "nothing";
            if (node.IsMap())
                return "a map";
            if (node.IsSequence())
                return "a list";
            return "'" + node.Scalar() + "'";
        }
    }  // namespace

    YamlField::YamlField(YAML::Node node, std::string source, std::string path)
        : node_(std::move(node)), source_(std::move(source)), path_(std::move(path))
    {
    }

    YamlField YamlField::loadFile(const std::string& path, const std::string& kind)
    {
        return parseText(readInputFile(path, kind), path);
    }

    YamlField YamlField::parseText(const std::string& text, const std::string& source)
    {
        checkYamlAliases(text, source);
        try
        {
            return YamlField(YAML::Load(text), source, "");
        }
        catch (const YAML::Exception& e)
        {
            if (e.mark.is_null())
                throw InputError(source, "malformed YAML: " + e.msg);
            throw InputError(source, "malformed YAML: " + e.msg + " (line " +
                                         std::to_string(e.mark.line + 1) + ", column " +
                                         std::to_string(e.mark.column + 1) + ")");
        }
    }

    void YamlField::requireMap() const
    {
        if (!node_.IsMap())
            fail("expected a map, got " + describe(node_));
    }

    bool YamlField::has(const char* key) const
    {
        if (isNull())
            return false;
        requireMap();
        const YAML::Node& constNode = node_;
        const YAML::Node child = constNode[key];
        return child.IsDefined() && !child.IsNull();
    }

    YamlField YamlField::required(const char* key) const
    {
        const std::string childPath = path_.empty() ? std::string(key) : path_ + "." + key;
        if (!has(key))
            throw InputError(source_ + ": " + childPath, "missing field");
        const YAML::Node& constNode = node_;
        return YamlField(constNode[key], source_, childPath);
    }

    YamlField YamlField::element(std::size_t i) const
    {
        const YAML::Node& constNode = node_;
        return YamlField(constNode[i], source_, path_ + "[" + std::to_string(i) + "]");
    }

    std::size_t YamlField::size() const
    {
        if (isNull())
            return 0;
        if (!node_.IsSequence())
            fail("expected a list, got " + describe(node_));
        return node_.size();
    }

    double YamlField::number() const
    {
        if (!node_.IsScalar())
            fail("expected a number, got " + describe(node_));
        double value = 0.0;
        try
        {
            value = node_.as<double>();
        }
        catch (const YAML::Exception&)
        {
            fail("expected a number, got " + describe(node_));
        }
        if (!std::isfinite(value))
            fail("expected a finite number, got " + describe(node_));
        return value;
    }

    long long YamlField::integer() const
    {
        if (!node_.IsScalar())
            fail("expected a whole number, got " + describe(node_));
        try
        {
            return node_.as<long long>();
        }
        catch (const YAML::Exception&)
        {
            fail("expected a whole number, got " + describe(node_));
        }
    }

    std::string YamlField::text() const
    {
        if (!node_.IsScalar())
            fail("expected text, got " + describe(node_));
        // YAML is UTF-8; bytes that are not would come back changed from our writer (found by fuzz_request).
        if (!isUtf8(node_.Scalar()))
            fail("text is not valid UTF-8");
        return node_.Scalar();
    }

    std::vector<double> YamlField::numbers() const
    {
        std::vector<double> values(size());
        for (std::size_t i = 0; i < values.size(); ++i)
            values[i] = element(i).number();
        return values;
    }

    std::vector<std::string> YamlField::texts() const
    {
        std::vector<std::string> values(size());
        for (std::size_t i = 0; i < values.size(); ++i)
            values[i] = element(i).text();
        return values;
    }

    std::string YamlField::where() const
    {
        return path_.empty() ? source_ : source_ + ": " + path_;
    }

    void YamlField::fail(const std::string& problem) const
    {
        throw InputError(where(), problem);
    }

    std::string exactNumberText(double value)
    {
        char buffer[64];
        const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
        std::string text(buffer, result.ptr);
        // Keep a decimal point or exponent so that readers of other languages see a float, not an integer.
        if (text.find_first_of(".eE") == std::string::npos && text.find_first_of("ni") == std::string::npos)
            text += ".0";
        return text;
    }
}  // namespace ompl_mgs
