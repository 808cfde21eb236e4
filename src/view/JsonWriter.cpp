#include <ompl_mgs/view/JsonWriter.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace ompl_mgs
{
    namespace
    {
        template <typename T>
        std::vector<std::uint8_t> littleEndianBytes(const std::vector<T>& values)
        {
            std::vector<std::uint8_t> bytes;
            bytes.reserve(values.size() * sizeof(T));
            for (const T& v : values)
            {
                // Through an unsigned integer of the same width: byte order from shifts, not from the host.
                using Bits =
                    std::conditional_t<sizeof(T) == 4, std::uint32_t,
                                       std::conditional_t<sizeof(T) == 2, std::uint16_t, std::uint8_t>>;
                Bits bits;
                std::memcpy(&bits, &v, sizeof(T));
                for (std::size_t b = 0; b < sizeof(T); ++b)
                    bytes.push_back(static_cast<std::uint8_t>(bits >> (8 * b)));
            }
            return bytes;
        }
    }  // namespace

    void JsonWriter::separate()
    {
        if (afterKey_)
        {
            afterKey_ = false;
            return;
        }
        if (!nonEmpty_.empty())
        {
            if (nonEmpty_.back())
                out_ += ',';
            nonEmpty_.back() = true;
        }
    }

    JsonWriter& JsonWriter::open(char bracket)
    {
        separate();
        out_ += bracket;
        nonEmpty_.push_back(false);
        return *this;
    }

    JsonWriter& JsonWriter::close(char bracket)
    {
        if (nonEmpty_.empty())
            throw std::logic_error(std::string("JsonWriter: '") + bracket + "' closes nothing");
        nonEmpty_.pop_back();
        out_ += bracket;
        return *this;
    }

    JsonWriter& JsonWriter::key(const std::string& name)
    {
        separate();
        out_ += quote(name);
        out_ += ':';
        afterKey_ = true;
        return *this;
    }

    JsonWriter& JsonWriter::value(const std::string& text)
    {
        separate();
        out_ += quote(text);
        return *this;
    }

    JsonWriter& JsonWriter::value(double number)
    {
        if (!std::isfinite(number))
            return null();
        separate();
        char buffer[32];
        const auto result = std::to_chars(buffer, buffer + sizeof(buffer), number);
        out_.append(buffer, result.ptr);
        return *this;
    }

    JsonWriter& JsonWriter::value(std::int64_t number)
    {
        separate();
        out_ += std::to_string(number);
        return *this;
    }

    JsonWriter& JsonWriter::value(bool flag)
    {
        separate();
        out_ += flag ? "true" : "false";
        return *this;
    }

    JsonWriter& JsonWriter::null()
    {
        separate();
        out_ += "null";
        return *this;
    }

    JsonWriter& JsonWriter::numbers(const std::vector<double>& values)
    {
        beginArray();
        for (double v : values)
            value(v);
        return endArray();
    }

    JsonWriter& JsonWriter::base64(const std::vector<float>& values)
    {
        return value(encodeBase64(littleEndianBytes(values)));
    }

    JsonWriter& JsonWriter::base64(const std::vector<std::uint32_t>& values)
    {
        return value(encodeBase64(littleEndianBytes(values)));
    }

    JsonWriter& JsonWriter::base64(const std::vector<std::uint16_t>& values)
    {
        return value(encodeBase64(littleEndianBytes(values)));
    }

    JsonWriter& JsonWriter::base64(const std::vector<std::uint8_t>& values)
    {
        return value(encodeBase64(values));
    }

    std::string JsonWriter::quote(const std::string& text)
    {
        static const char* hex = "0123456789abcdef";
        std::string out = "\"";
        for (const char c : text)
        {
            const auto u = static_cast<unsigned char>(c);
            if (c == '"' || c == '\\')
            {
                out += '\\';
                out += c;
            }
            // Control characters, and the characters that could end a <script> element or start an entity.
            else if (u < 0x20 || c == '<' || c == '>' || c == '&')
            {
                out += "\\u00";
                out += hex[u >> 4];
                out += hex[u & 15];
            }
            else
                out += c;
        }
        out += '"';
        return out;
    }

    std::string JsonWriter::encodeBase64(const std::vector<std::uint8_t>& bytes)
    {
        static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        std::string out;
        out.reserve((bytes.size() + 2) / 3 * 4);
        std::size_t i = 0;
        for (; i + 2 < bytes.size(); i += 3)
        {
            const std::uint32_t v =
                (std::uint32_t(bytes[i]) << 16) | (std::uint32_t(bytes[i + 1]) << 8) | bytes[i + 2];
            out += alphabet[(v >> 18) & 63];
            out += alphabet[(v >> 12) & 63];
            out += alphabet[(v >> 6) & 63];
            out += alphabet[v & 63];
        }
        if (i < bytes.size())
        {
            std::uint32_t v = std::uint32_t(bytes[i]) << 16;
            if (i + 1 < bytes.size())
                v |= std::uint32_t(bytes[i + 1]) << 8;
            out += alphabet[(v >> 18) & 63];
            out += alphabet[(v >> 12) & 63];
            out += i + 1 < bytes.size() ? alphabet[(v >> 6) & 63] : '=';
            out += '=';
        }
        return out;
    }
}  // namespace ompl_mgs
