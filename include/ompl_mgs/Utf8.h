#pragma once
// Whether text is well-formed UTF-8, for readers of user files: YAML is UTF-8 and our YAML writer changes
// other bytes; urdfdom's XML parser reads names with other bytes differently from ours.

#include <cstdint>
#include <string>

namespace ompl_mgs
{
    /// No stray continuation bytes, no overlong forms, no surrogates, nothing above U+10FFFF.
    inline bool isUtf8(const std::string& text)
    {
        for (std::size_t i = 0; i < text.size();)
        {
            const auto byte = [&](std::size_t k)
            {
                return static_cast<unsigned char>(text[k]);
            };
            const unsigned char lead = byte(i);
            std::size_t length = 0;
            std::uint32_t code = 0;
            if (lead < 0x80)
                length = 1, code = lead;
            else if ((lead & 0xE0) == 0xC0)
                length = 2, code = lead & 0x1F;
            else if ((lead & 0xF0) == 0xE0)
                length = 3, code = lead & 0x0F;
            else if ((lead & 0xF8) == 0xF0)
                length = 4, code = lead & 0x07;
            else
                return false;
            if (i + length > text.size())
                return false;
            for (std::size_t k = 1; k < length; ++k)
            {
                if ((byte(i + k) & 0xC0) != 0x80)
                    return false;
                code = (code << 6) | (byte(i + k) & 0x3F);
            }
            const std::uint32_t smallest[5] = {0, 0, 0x80, 0x800, 0x10000};
            if (code < smallest[length] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF))
                return false;
            i += length;
        }
        return true;
    }
}  // namespace ompl_mgs
