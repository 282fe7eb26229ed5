#include "gl/GlFunctions.h"

#include <cstdio>

namespace rt {

GlFunctions::GlFunctions(const GlProcResolver &resolve)
{
#define RT_GL_RESOLVE(type, name)                                                                                      \
    name = reinterpret_cast<type>(resolve("gl" #name));                                                                \
    if (!name)                                                                                                         \
        throw GlError("OpenGL function gl" #name " is not available in this context");
    RT_GL_FUNCTIONS(RT_GL_RESOLVE)
#undef RT_GL_RESOLVE
}

void GlFunctions::check(const char *what) const
{
    const GLenum error = GetError();
    if (error != GL_NO_ERROR) {
        char code[16];
        std::snprintf(code, sizeof code, "0x%04x", error);
        throw GlError(std::string(what) + ": GL error " + code);
    }
}

} // namespace rt
