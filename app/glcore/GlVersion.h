// Which OpenGL the ray tracer runs on: 4.1 core or later, the most macOS offers. Its
// shaders are GLSL 4.10 (shader/ShaderSource) and its host calls stop at 4.1
// (glcore/GlFunctions). Every context provider (the window, EGL, OSMesa, Qt) asks for
// tracerContextVersions in turn, highest first, and refuses a context below
// tracerMinimumGlVersion with glVersionRefusal's one message.
#pragma once

#include "context/GlProcResolver.h"

#include <array>
#include <string>

namespace rt {

struct GlVersion {
    int major = 0;
    int minor = 0;
};

constexpr bool operator<(GlVersion a, GlVersion b)
{
    return a.major != b.major ? a.major < b.major : a.minor < b.minor;
}

constexpr GlVersion tracerMinimumGlVersion {4, 1};
// What a provider asks for, in this order: 4.5 (Mesa and the current desktop drivers),
// then 4.1 (macOS, older drivers). Some drivers give their highest version whatever is
// asked; others refuse a version above theirs, hence the second try.
constexpr std::array<GlVersion, 2> tracerContextVersions {{{4, 5}, {4, 1}}};

// The version at the start of a GL_VERSION string: "4.5 (Core Profile) Mesa 22.3.6" is
// 4.5, "3.3 (Compatibility Profile) Mesa" 3.3; {0, 0} for a text that does not start
// with major.minor (no context, an empty string).
GlVersion parseGlVersion(const std::string &glVersionText);

// The version of the context current on this thread, from its GL_VERSION string ({0, 0}
// where it has none).
GlVersion currentGlVersion(const GlProcResolver &resolver);

// "4.1"
std::string glVersionText(GlVersion version);

// Empty when a context of version `got` runs the tracer; else the message that says why
// not, naming both versions: "this system's OpenGL is 3.3; the ray tracer needs OpenGL 4.1
// core or later". An unknown version (0.0, no context at all) says so instead of 0.0.
std::string glVersionRefusal(GlVersion got);

} // namespace rt
