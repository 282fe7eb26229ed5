// Assembling GLSL from the project's shader files (compiled in as Qt resources).
#pragma once

#include "scene/FrameView.h"
#include "shader/ShaderFeatures.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace rt {

class ShaderSourceError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The GLSL the tracer's shaders are written in and compiled as, on every context: OpenGL
// 4.1 core's, the most macOS offers. Later GLs compile it unchanged, so there is one
// dialect; a validator (or the compute-shader harness, which needs 4.30) asks
// assembleShader for another version.
constexpr int tracerGlslVersion = 410;

// "#version 410 core\n" for 410: the first line of a shader of that GLSL version.
std::string glslVersionLine(int glslVersion);

// The text of raytrace_shaders/<name>, with every line `#include "other.glsl"` replaced
// by that file's (expanded) text, prefixed by glslVersionLine(glslVersion) and `preamble`
// (the feature #defines). GLSL itself has no #include; this keeps one copy of each
// function for glsl.frag and the shader unit harness. Throws ShaderSourceError.
std::string assembleShader(const std::string &name, const std::string &preamble, int glslVersion = tracerGlslVersion);

// The GLSL versions the shaders are validated in (tools/shader_variants), the renderer's
// tracerGlslVersion first.
const std::vector<int> &glslVersions();

// The ray-tracing program's defines for a feature set and a view: what tells two of its
// programs apart (the renderer's cache key).
std::string tracerProgramDefines(const ShaderFeatures &features, FrameView view);

// The ray-tracing program of those defines: its two stages' full source.
struct TracerProgramSource {
    std::string vertex;
    std::string fragment;
};
TracerProgramSource tracerProgramSource(const std::string &defines, int glslVersion = tracerGlslVersion);

} // namespace rt
