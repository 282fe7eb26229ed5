// Compiling and linking GLSL programs: the one place that turns shader text into a
// program and a failure into a GlError carrying the compiler's or linker's log.
#pragma once

#include "gl/GlFunctions.h"

#include <string>
#include <vector>

namespace rt {

struct ShaderStage {
    GLenum stage; // GL_VERTEX_SHADER, GL_FRAGMENT_SHADER, GL_COMPUTE_SHADER
    std::string source;
    std::string name; // for messages
};

// Compiles every stage and links them; the shader objects are released either way.
// Throws GlError with the log of the stage or link that failed.
GLuint buildProgram(const GlFunctions &gl, const std::vector<ShaderStage> &stages, const std::string &programName);

} // namespace rt
