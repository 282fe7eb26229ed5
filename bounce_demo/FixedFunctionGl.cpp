#include "FixedFunctionGl.h"

#include <string>

namespace rt::bounce {

namespace {

template<class Function>
void resolveInto(Function &function, const GlProcResolver &resolve, const char *name, std::string &missing)
{
    function = reinterpret_cast<Function>(resolve(name));
    if (!function)
        missing += missing.empty() ? name : std::string(", ") + name;
}

std::string errorName(GLenum error)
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

} // namespace

FixedFunctionGl::FixedFunctionGl(const GlProcResolver &resolve)
{
    std::string missing;
#define BOUNCE_GL1_RESOLVE(name) resolveInto(name, resolve, #name, missing);
#define BOUNCE_GL3_RESOLVE(name, type) resolveInto(name, resolve, #name, missing);
    BOUNCE_GL1_FUNCTIONS(BOUNCE_GL1_RESOLVE)
    BOUNCE_GL3_FUNCTIONS(BOUNCE_GL3_RESOLVE)
#undef BOUNCE_GL1_RESOLVE
#undef BOUNCE_GL3_RESOLVE
    if (!missing.empty())
        throw GlFunctionError("the GL context lacks " + missing);

    // A core profile resolves glBegin too, but every call is an error that draws
    // nothing: Qt under xcb hands out core when asked for compatibility without
    // QSurfaceFormat::DeprecatedFunctions.
    GLint profile = 0;
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
    glGetError(); // contexts older than 3.2 do not know the query; they are compatibility contexts
    if (profile & GL_CONTEXT_CORE_PROFILE_BIT) {
        const GLubyte *version = glGetString(GL_VERSION);
        throw GlFunctionError(std::string("fixed-function GL needs a compatibility profile context, got ")
            + (version ? reinterpret_cast<const char *>(version) : "a core profile"));
    }
}

void FixedFunctionGl::checkError(const char *what) const
{
    const GLenum error = glGetError();
    if (error != GL_NO_ERROR)
        throw GlFunctionError(std::string(what) + " failed: " + errorName(error));
}

} // namespace rt::bounce
