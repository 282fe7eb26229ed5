// The fixed-function OpenGL entry points the bounce demo calls, resolved through the
// context that draws: EGL or OSMesa headless, or the Qt window's QOpenGLContext.
//
// Why a table and not the linked gl* symbols: with OSMesa the gl* symbols on the link
// line belong to GLVND's libGL (Qt5::Gui brings it), whose stubs silently do nothing
// without a GLX or EGL context. Calls read as usual: gl.glBegin(GL_QUADS).
#pragma once

#include "context/GlProcResolver.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <stdexcept>

namespace rt::bounce {

// OpenGL 1.x functions: GL/gl.h declares them, their types come from the declarations.
#define BOUNCE_GL1_FUNCTIONS(X)                                                                                        \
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
    X(glEnable)                                                                                                        \
    X(glDisable)                                                                                                       \
    X(glBlendFunc)                                                                                                     \
    X(glDepthMask)                                                                                                     \
    X(glDepthFunc)                                                                                                     \
    X(glColorMask)                                                                                                     \
    X(glStencilFunc)                                                                                                   \
    X(glStencilOp)                                                                                                     \
    X(glClear)                                                                                                         \
    X(glClearColor)                                                                                                    \
    X(glClearStencil)                                                                                                  \
    X(glClearDepth)                                                                                                    \
    X(glLightfv)                                                                                                       \
    X(glLightModelfv)                                                                                                  \
    X(glLightModeli)                                                                                                   \
    X(glMaterialfv)                                                                                                    \
    X(glFrontFace)                                                                                                     \
    X(glShadeModel)                                                                                                    \
    X(glViewport)                                                                                                      \
    X(glPolygonOffset)                                                                                                 \
    X(glGenTextures)                                                                                                   \
    X(glDeleteTextures)                                                                                                \
    X(glBindTexture)                                                                                                   \
    X(glTexImage2D)                                                                                                    \
    X(glTexParameteri)                                                                                                 \
    X(glTexEnvi)                                                                                                       \
    X(glPixelStorei)                                                                                                   \
    X(glReadPixels)                                                                                                    \
    X(glGetError)                                                                                                      \
    X(glGetString)                                                                                                     \
    X(glGetIntegerv)

// OpenGL 3.0 framebuffer objects, for the headless renderer: glext.h names their types.
#define BOUNCE_GL3_FUNCTIONS(X)                                                                                        \
    X(glGenFramebuffers, PFNGLGENFRAMEBUFFERSPROC)                                                                     \
    X(glDeleteFramebuffers, PFNGLDELETEFRAMEBUFFERSPROC)                                                               \
    X(glBindFramebuffer, PFNGLBINDFRAMEBUFFERPROC)                                                                     \
    X(glFramebufferRenderbuffer, PFNGLFRAMEBUFFERRENDERBUFFERPROC)                                                     \
    X(glCheckFramebufferStatus, PFNGLCHECKFRAMEBUFFERSTATUSPROC)                                                       \
    X(glGenRenderbuffers, PFNGLGENRENDERBUFFERSPROC)                                                                   \
    X(glDeleteRenderbuffers, PFNGLDELETERENDERBUFFERSPROC)                                                             \
    X(glBindRenderbuffer, PFNGLBINDRENDERBUFFERPROC)                                                                   \
    X(glRenderbufferStorage, PFNGLRENDERBUFFERSTORAGEPROC)

// The context lacks an entry point, or it is not the compatibility profile that
// fixed-function GL needs; what() says which.
class GlFunctionError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct FixedFunctionGl {
    // Resolves every entry point through `resolve` with the context current, and checks
    // that the context runs fixed-function GL. Throws GlFunctionError.
    explicit FixedFunctionGl(const GlProcResolver &resolve);

    // Throws GlFunctionError naming `what` when glGetError reports an error.
    void checkError(const char *what) const;

#define BOUNCE_GL1_MEMBER(name) decltype(&::name) name = nullptr;
#define BOUNCE_GL3_MEMBER(name, type) type name = nullptr;
    BOUNCE_GL1_FUNCTIONS(BOUNCE_GL1_MEMBER)
    BOUNCE_GL3_FUNCTIONS(BOUNCE_GL3_MEMBER)
#undef BOUNCE_GL1_MEMBER
#undef BOUNCE_GL3_MEMBER
};

} // namespace rt::bounce
