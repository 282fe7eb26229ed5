#include "FixedFunctionGl.h"

#include <string>

namespace rt::bounce {

FixedFunctionGl::FixedFunctionGl(const GlProcResolver &resolve)
    : GlFunctions(resolve)
{
    std::string missing;
#define BOUNCE_FIXED_RESOLVE(name) resolveGlFunction(name, resolve, #name, missing);
    BOUNCE_FIXED_FUNCTIONS(BOUNCE_FIXED_RESOLVE)
#undef BOUNCE_FIXED_RESOLVE
    if (!missing.empty())
        throw GlError("the GL context lacks " + missing);

    // A core profile resolves glBegin too, but every call is an error that draws
    // nothing: Qt under xcb hands out core when asked for compatibility without
    // QSurfaceFormat::DeprecatedFunctions.
    GLint profile = 0;
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
    glGetError(); // contexts older than 3.2 do not know the query; they are compatibility contexts
    if (profile & GL_CONTEXT_CORE_PROFILE_BIT) {
        const GLubyte *version = glGetString(GL_VERSION);
        throw GlError(std::string("fixed-function GL needs a compatibility profile context, got ")
            + (version ? reinterpret_cast<const char *>(version) : "a core profile"));
    }
}

} // namespace rt::bounce
