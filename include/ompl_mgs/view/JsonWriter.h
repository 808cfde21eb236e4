#pragma once
// A small JSON writer for the plan view's data: keys in the order written, numbers in their shortest
// round-trip form and large arrays as base64 of little-endian bytes, so that the same data give the same
// bytes on any machine. Strings escape '<', '>' and '&' as well, so the text can sit inside an HTML <script>.

#include <cstdint>
#include <string>
#include <vector>

namespace ompl_mgs
{
    class JsonWriter
    {
      public:
        JsonWriter& beginObject() { return open('{'); }
        JsonWriter& endObject() { return close('}'); }
        JsonWriter& beginArray() { return open('['); }
        JsonWriter& endArray() { return close(']'); }
        /// The key of the next value (inside an object).
        JsonWriter& key(const std::string& name);

        JsonWriter& value(const std::string& text);
        JsonWriter& value(const char* text) { return value(std::string(text)); }
        JsonWriter& value(double number);  ///< non-finite numbers have no JSON form: null
        JsonWriter& value(std::int64_t number);
        JsonWriter& value(int number) { return value(static_cast<std::int64_t>(number)); }
        JsonWriter& value(std::size_t number) { return value(static_cast<std::int64_t>(number)); }
        JsonWriter& value(bool flag);
        JsonWriter& null();
        /// A short list of numbers written out (poses, sizes).
        JsonWriter& numbers(const std::vector<double>& values);

        /// Base64 of the values' little-endian bytes (float32, uint32, uint16, uint8).
        JsonWriter& base64(const std::vector<float>& values);
        JsonWriter& base64(const std::vector<std::uint32_t>& values);
        JsonWriter& base64(const std::vector<std::uint16_t>& values);
        JsonWriter& base64(const std::vector<std::uint8_t>& values);

        const std::string& text() const { return out_; }

        /// The JSON string literal of text (quotes included).
        static std::string quote(const std::string& text);
        /// Standard base64 (RFC 4648, with padding).
        static std::string encodeBase64(const std::vector<std::uint8_t>& bytes);

      private:
        void separate();
        JsonWriter& open(char bracket);
        JsonWriter& close(char bracket);

        std::string out_;
        /// Per open container: whether it already holds an element.
        std::vector<bool> nonEmpty_;
        bool afterKey_{false};
    };
}  // namespace ompl_mgs
