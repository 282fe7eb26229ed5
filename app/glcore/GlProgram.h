// Compiling and linking GLSL programs: the one place that turns shader text into a
// program and a failure into a GlError carrying the compiler's or linker's log.
#pragma once

#include "glcore/GlFunctions.h"

#include <string>
#include <utility>
#include <vector>

namespace rt {

struct ShaderStage {
    GLenum stage; // GL_VERTEX_SHADER, GL_FRAGMENT_SHADER, GL_COMPUTE_SHADER
    std::string source;
    std::string name; // for messages
};

// A linked program, deleted when it goes (with its context current). Moves, never copies.
class GlProgram {
public:
    // Compiles every stage and links them; the shader objects are released either way.
    // Throws GlError with the log of the stage or link that failed.
    GlProgram(const GlFunctions &gl, const std::vector<ShaderStage> &stages, const std::string &programName);
    ~GlProgram();
    GlProgram(GlProgram &&other) noexcept
        : m_gl(std::exchange(other.m_gl, nullptr))
        , m_name(std::exchange(other.m_name, 0))
    {
    }
    GlProgram &operator=(GlProgram &&other) = delete;
    GlProgram(const GlProgram &) = delete;
    GlProgram &operator=(const GlProgram &) = delete;

    GLuint name() const { return m_name; }
    // The uniform's location, -1 when the program has no such active uniform (a
    // specialised shader compiles some out; glUniform* ignores -1).
    GLint uniformLocation(const char *uniform) const;
    // Binds the uniform block named `block` to binding point `binding` (what GLSL 4.20's
    // layout(binding = N) says in the shader; OpenGL 4.1 has it from the host only).
    // Nothing where the program has no such active block (a specialised shader's).
    void bindUniformBlock(const char *block, GLuint binding) const;

private:
    const GlFunctions *m_gl = nullptr;
    GLuint m_name = 0;
};

} // namespace rt
