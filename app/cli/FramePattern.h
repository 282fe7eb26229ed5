// The -o of raytrace --sequence: a file name with one printf-style frame-number
// conversion, e.g. frames/ball_%04d.png (docs/cli.md). The conversion is filled in
// here, never by printf itself, so a pattern from the command line cannot reach a
// format string.
#pragma once

#include <string>

namespace rt {

class FramePattern {
public:
    // Accepts exactly one %d, %Nd or %0Nd (N from 1 to 9) and any number of %% (a
    // literal %); throws UsageError for anything else, with the pattern in the message.
    explicit FramePattern(const std::string &pattern);

    // The file name of frame `frame` (>= 0): zero- or space-padded to the width.
    std::string fileName(int frame) const;

private:
    std::string m_prefix, m_suffix; // %% already turned into %
    int m_width = 0;
    bool m_zeroPadded = false;
};

} // namespace rt
