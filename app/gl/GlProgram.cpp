#include "gl/GlProgram.h"

#include <algorithm>

namespace rt {

namespace {

std::string shaderLog(const GlFunctions &gl, GLuint shader)
{
    GLint length = 0;
    gl.GetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    gl.GetShaderInfoLog(shader, length, nullptr, log.data());
    return log.c_str();
}

std::string programLog(const GlFunctions &gl, GLuint program)
{
    GLint length = 0;
    gl.GetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    gl.GetProgramInfoLog(program, length, nullptr, log.data());
    return log.c_str();
}

} // namespace

GLuint buildProgram(const GlFunctions &gl, const std::vector<ShaderStage> &stages, const std::string &programName)
{
    std::vector<GLuint> shaders;
    auto releaseShaders = [&] {
        for (GLuint shader : shaders)
            gl.DeleteShader(shader);
    };
    for (const ShaderStage &stage : stages) {
        const GLuint shader = gl.CreateShader(stage.stage);
        shaders.push_back(shader);
        const char *text = stage.source.c_str();
        gl.ShaderSource(shader, 1, &text, nullptr);
        gl.CompileShader(shader);
        GLint ok = GL_FALSE;
        gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
        if (!ok) {
            const std::string log = shaderLog(gl, shader);
            releaseShaders();
            throw GlError("cannot compile " + stage.name + ":\n" + log);
        }
    }
    const GLuint program = gl.CreateProgram();
    for (GLuint shader : shaders)
        gl.AttachShader(program, shader);
    gl.LinkProgram(program);
    releaseShaders(); // the program keeps what it needs
    GLint ok = GL_FALSE;
    gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        const std::string log = programLog(gl, program);
        gl.DeleteProgram(program);
        throw GlError("cannot link " + programName + ":\n" + log);
    }
    return program;
}

} // namespace rt
