#include "glcore/GlFunctions.h"

namespace rt {

std::string glErrorName(GLenum error)
{
    switch (error) {
    case GL_INVALID_ENUM:
        return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
        return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
        return "GL_INVALID_OPERATION";
    case GL_STACK_OVERFLOW:
        return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW:
        return "GL_STACK_UNDERFLOW";
    case GL_OUT_OF_MEMORY:
        return "GL_OUT_OF_MEMORY";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
        return "GL_INVALID_FRAMEBUFFER_OPERATION";
    default:
        return "GL error " + std::to_string(error);
    }
}

GlFunctions::GlFunctions(const GlProcResolver &resolve)
{
    std::string missing;
#define RT_GL1_RESOLVE(name) resolveGlFunction(name, resolve, #name, missing);
#define RT_GL_EXT_RESOLVE(name, type) resolveGlFunction(name, resolve, #name, missing);
    RT_GL1_FUNCTIONS(RT_GL1_RESOLVE)
    RT_GL_EXT_FUNCTIONS(RT_GL_EXT_RESOLVE)
#undef RT_GL1_RESOLVE
#undef RT_GL_EXT_RESOLVE
    if (!missing.empty())
        throw GlError("the GL context lacks " + missing);
}

void GlFunctions::check(const char *what) const
{
    const GLenum error = glGetError();
    if (error != GL_NO_ERROR)
        throw GlError(std::string(what) + ": " + glErrorName(error));
}

} // namespace rt
