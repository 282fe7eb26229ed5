#include "cli/FramePattern.h"

#include "cli/CommandLine.h"

#include <cctype>

namespace rt {

namespace {

[[noreturn]] void refuse(const std::string &pattern, const std::string &problem)
{
    throw UsageError("-o \"" + pattern + "\" with --sequence: " + problem
        + " (a frame-number pattern has one %d, %4d or %04d, and %% for a literal %)");
}

} // namespace

FramePattern::FramePattern(const std::string &pattern)
{
    bool converted = false;
    std::string *out = &m_prefix;
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        if (pattern[i] != '%') {
            *out += pattern[i];
            continue;
        }
        if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
            *out += '%';
            ++i;
            continue;
        }
        // A conversion: %, an optional 0, an optional width of one digit 1-9, d.
        std::size_t j = i + 1;
        const bool zero = j < pattern.size() && pattern[j] == '0';
        if (zero)
            ++j;
        int width = 0;
        if (j < pattern.size() && pattern[j] >= '1' && pattern[j] <= '9')
            width = pattern[j++] - '0';
        if (j >= pattern.size() || pattern[j] != 'd' || (zero && width == 0))
            refuse(pattern, "unsupported conversion \"" + pattern.substr(i, j + 1 - i) + "\"");
        if (converted)
            refuse(pattern, "more than one frame-number conversion");
        converted = true;
        m_zeroPadded = zero;
        m_width = width;
        out = &m_suffix;
        i = j;
    }
    if (!converted)
        refuse(pattern, "no frame-number conversion, every frame would overwrite the last");
}

std::string FramePattern::fileName(int frame) const
{
    std::string number = std::to_string(frame);
    if (static_cast<int>(number.size()) < m_width)
        number.insert(0, static_cast<std::size_t>(m_width) - number.size(), m_zeroPadded ? '0' : ' ');
    return m_prefix + number + m_suffix;
}

} // namespace rt
