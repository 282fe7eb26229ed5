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

// The GLSL versions the shaders are written for (`#version N core`), the renderer's
// first: what the portability check (tools/shader_variants) validates each program in.
const std::vector<int> &glslVersions();

// The text of raytrace_shaders/<name>, with every line `#include "other.glsl"` replaced
// by that file's (expanded) text, prefixed by `#version <glslVersion> core` and
// `preamble` (the feature #defines). GLSL itself has no #include; this keeps one copy of
// each function for glsl.frag and the shader unit harness. Throws ShaderSourceError.
std::string assembleShader(const std::string &name, const std::string &preamble, int glslVersion = 450);

// The ray-tracing program's defines for a feature set and a view: what tells two of its
// programs apart (the renderer's cache key).
std::string tracerProgramDefines(const ShaderFeatures &features, FrameView view);

// The ray-tracing program of those defines: its two stages' full source.
struct TracerProgramSource {
    std::string vertex;
    std::string fragment;
};
TracerProgramSource tracerProgramSource(const std::string &defines, int glslVersion = 450);

} // namespace rt
