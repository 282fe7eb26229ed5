#include "meshgen/GeneratedMesh.h"

#include <charconv>

namespace rt {

std::string meshNumberText(double value, int significantDigits)
{
    char text[32];
    // -0 and 0 are one number; printing both alike keeps the text stable.
    const auto written = std::to_chars(
        text, text + sizeof text, value == 0.0 ? 0.0 : value, std::chars_format::general, significantDigits);
    return std::string(text, written.ptr);
}

} // namespace rt
