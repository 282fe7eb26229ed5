// The fixed-function OpenGL entry points the bounce demo calls (glBegin, glMaterialfv,
// glLightfv, the matrix stack, ...), on top of the project's GL function table
// (glcore/GlFunctions.h) and in its style: resolved through the context that draws
// (EGL or OSMesa headless, or the Qt window's QOpenGLContext), typed by GL/gl.h's
// declarations, called as usual: gl.glBegin(GL_QUADS).
//
// Why a second table here and not in glcore: only the demo draws fixed-function GL, and
// only a compatibility-profile context has these functions; the tracer's core contexts
// resolve the shared table alone.
#pragma once

#include "glcore/GlFunctions.h"

namespace rt::bounce {

// OpenGL 1.x, removed from the core profile.
#define BOUNCE_FIXED_FUNCTIONS(X)                                                                                      \
    X(glBegin)                                                                                                         \
    X(glEnd)                                                                                                           \
    X(glVertex3f)                                                                                                      \
    X(glVertex3fv)                                                                                                     \
    X(glNormal3f)                                                                                                      \
    X(glNormal3fv)                                                                                                     \
    X(glTexCoord2f)                                                                                                    \
    X(glColor4f)                                                                                                       \
    X(glMatrixMode)                                                                                                    \
    X(glLoadMatrixf)                                                                                                   \
    X(glPushMatrix)                                                                                                    \
    X(glPopMatrix)                                                                                                     \
    X(glTranslatef)                                                                                                    \
    X(glRotatef)                                                                                                       \
    X(glScalef)                                                                                                        \
    X(glLightfv)                                                                                                       \
    X(glLightModelfv)                                                                                                  \
    X(glLightModeli)                                                                                                   \
    X(glMaterialfv)                                                                                                    \
    X(glShadeModel)                                                                                                    \
    X(glTexEnvi)

struct FixedFunctionGl : GlFunctions {
    // Resolves every entry point, the shared ones and these, with the context current,
    // and checks that the context runs fixed-function GL. Throws GlError.
    explicit FixedFunctionGl(const GlProcResolver &resolve);

// NOLINTBEGIN(bugprone-macro-parentheses): the arguments are names to declare, not expressions
#define BOUNCE_FIXED_MEMBER(name) decltype(&::name) name = nullptr;
    BOUNCE_FIXED_FUNCTIONS(BOUNCE_FIXED_MEMBER)
#undef BOUNCE_FIXED_MEMBER
    // NOLINTEND(bugprone-macro-parentheses)
};

} // namespace rt::bounce
