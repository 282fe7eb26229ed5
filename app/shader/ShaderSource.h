// Assembling GLSL from the project's shader files (compiled in as Qt resources).
#pragma once

#include <stdexcept>
#include <string>

namespace rt {

class ShaderSourceError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The text of raytrace_shaders/<name>, with every line `#include "other.glsl"` replaced
// by that file's (expanded) text, prefixed by `#version 450 core` and `preamble` (the
// feature #defines). GLSL itself has no #include; this keeps one copy of each function
// for glsl.frag and the shader unit harness. Throws ShaderSourceError.
std::string assembleShader(const std::string &name, const std::string &preamble);

} // namespace rt
