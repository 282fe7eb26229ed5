#include "glcore/GlProgram.h"

#include <algorithm>

namespace rt {

namespace {

std::string shaderLog(const GlFunctions &gl, GLuint shader)
{
    GLint length = 0;
    gl.glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    GLsizei written = 0; // without the terminating zero that length counts
    gl.glGetShaderInfoLog(shader, length, &written, log.data());
    log.resize(static_cast<std::size_t>(written));
    return log;
}

std::string programLog(const GlFunctions &gl, GLuint program)
{
    GLint length = 0;
    gl.glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    GLsizei written = 0;
    gl.glGetProgramInfoLog(program, length, &written, log.data());
    log.resize(static_cast<std::size_t>(written));
    return log;
}

} // namespace

GlProgram::GlProgram(const GlFunctions &gl, const std::vector<ShaderStage> &stages, const std::string &programName)
    : m_gl(&gl)
{
    std::vector<GLuint> shaders;
    auto releaseShaders = [&] {
        for (GLuint shader : shaders)
            gl.glDeleteShader(shader);
    };
    for (const ShaderStage &stage : stages) {
        const GLuint shader = gl.glCreateShader(stage.stage);
        shaders.push_back(shader);
        const char *text = stage.source.c_str();
        gl.glShaderSource(shader, 1, &text, nullptr);
        gl.glCompileShader(shader);
        GLint ok = GL_FALSE;
        gl.glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
        if (!ok) {
            const std::string log = shaderLog(gl, shader);
            releaseShaders();
            throw GlError("cannot compile " + stage.name + ":\n" + log);
        }
    }
    const GLuint program = gl.glCreateProgram();
    for (GLuint shader : shaders)
        gl.glAttachShader(program, shader);
    gl.glLinkProgram(program);
    releaseShaders(); // the program keeps what it needs
    GLint ok = GL_FALSE;
    gl.glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        const std::string log = programLog(gl, program);
        gl.glDeleteProgram(program);
        throw GlError("cannot link " + programName + ":\n" + log);
    }
    m_name = program;
}

GlProgram::~GlProgram()
{
    if (m_name)
        m_gl->glDeleteProgram(m_name);
}

GLint GlProgram::uniformLocation(const char *uniform) const
{
    return m_gl->glGetUniformLocation(m_name, uniform);
}

void GlProgram::bindUniformBlock(const char *block, GLuint binding) const
{
    const GLuint index = m_gl->glGetUniformBlockIndex(m_name, block);
    if (index != GL_INVALID_INDEX)
        m_gl->glUniformBlockBinding(m_name, index, binding);
}

} // namespace rt
