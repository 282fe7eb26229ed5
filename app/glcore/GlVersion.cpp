#include "glcore/GlVersion.h"

#include <GL/gl.h>

#include <cctype>
#include <cstddef>

namespace rt {

namespace {

// The digits at text[at...] as a number, at moved past them; -1 where there are none.
int readNumber(const std::string &text, std::size_t &at)
{
    int value = -1;
    for (; at < text.size() && std::isdigit(static_cast<unsigned char>(text[at])) != 0; ++at)
        value = (value < 0 ? 0 : value * 10) + (text[at] - '0');
    return value;
}

} // namespace

GlVersion parseGlVersion(const std::string &glVersionText)
{
    std::size_t at = 0;
    const int major = readNumber(glVersionText, at);
    if (major < 0 || at >= glVersionText.size() || glVersionText[at] != '.')
        return {};
    ++at;
    const int minor = readNumber(glVersionText, at);
    return minor < 0 ? GlVersion {} : GlVersion {major, minor};
}

GlVersion currentGlVersion(const GlProcResolver &resolver)
{
    const auto getString = reinterpret_cast<decltype(&::glGetString)>(resolver("glGetString"));
    const auto *text = getString ? reinterpret_cast<const char *>(getString(GL_VERSION)) : nullptr;
    return parseGlVersion(text ? text : "");
}

std::string glVersionText(GlVersion version)
{
    return std::to_string(version.major) + "." + std::to_string(version.minor);
}

std::string glVersionRefusal(GlVersion got)
{
    if (!(got < tracerMinimumGlVersion))
        return {};
    const std::string needed
        = "the ray tracer needs OpenGL " + glVersionText(tracerMinimumGlVersion) + " core or later";
    if (got.major == 0)
        return "no OpenGL version could be read from this system's context; " + needed;
    return "this system's OpenGL is " + glVersionText(got) + "; " + needed;
}

} // namespace rt
