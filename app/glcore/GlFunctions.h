// The project's one GL function table: the OpenGL 4.1 core entry points that the ray
// tracer's renderer, the shader numerics harness and bounce_demo call, resolved through the
// current context's GlProcResolver (EGL, OSMesa or Qt's QOpenGLContext). Calls read as
// usual, gl.glBindBuffer(...), but never go through the gl* symbols on the link line:
// with OSMesa those reach GLVND's stub and silently do nothing (docs/headless-gl.md).
//
// No type here is written by hand: the OpenGL 1.0-1.3 functions are declared by
// GL/gl.h, so their types are decltype(&::glName); the later ones have glext.h's
// PFNGL...PROC typedefs. bounce_demo's fixed-function entry points (glBegin,
// glMaterialfv, ...) are a second table in the same style on top of this one
// (bounce_demo/FixedFunctionGl.h): only the demo calls them, and a core context, the
// tracer's, does not have them.
//
// This header brings the system GL headers: keep it out of headers that Qt's GUI code
// includes (RayRenderer.h only forward-declares what it owns).
#pragma once

#include "context/GlProcResolver.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <stdexcept>
#include <string>

namespace rt {

// A GL call failed, an entry point is missing, or a GL object cannot be made; what()
// says what was being done and, for GL errors, the error's name (GL_INVALID_OPERATION).
class GlError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// "GL_INVALID_ENUM", ...; "GL error <number>" for a value that is not an error code.
std::string glErrorName(GLenum error);

// OpenGL 1.0-1.3, which GL/gl.h declares: valid in core and compatibility profiles.
#define RT_GL1_FUNCTIONS(X)                                                                                            \
    X(glGetString)                                                                                                     \
    X(glGetError)                                                                                                      \
    X(glGetIntegerv)                                                                                                   \
    X(glViewport)                                                                                                      \
    X(glEnable)                                                                                                        \
    X(glDisable)                                                                                                       \
    X(glBlendFunc)                                                                                                     \
    X(glBlendColor)                                                                                                    \
    X(glDepthMask)                                                                                                     \
    X(glDepthFunc)                                                                                                     \
    X(glColorMask)                                                                                                     \
    X(glStencilFunc)                                                                                                   \
    X(glStencilOp)                                                                                                     \
    X(glFrontFace)                                                                                                     \
    X(glPolygonOffset)                                                                                                 \
    X(glClear)                                                                                                         \
    X(glClearColor)                                                                                                    \
    X(glClearDepth)                                                                                                    \
    X(glClearStencil)                                                                                                  \
    X(glDrawArrays)                                                                                                    \
    X(glReadPixels)                                                                                                    \
    X(glPixelStorei)                                                                                                   \
    X(glGenTextures)                                                                                                   \
    X(glDeleteTextures)                                                                                                \
    X(glBindTexture)                                                                                                   \
    X(glActiveTexture)                                                                                                 \
    X(glTexImage2D)                                                                                                    \
    X(glTexParameteri)                                                                                                 \
    X(glReadBuffer)

// OpenGL 1.5-4.1, typed by glext.h: nothing later, so that the table resolves on every
// context the tracer runs on (macOS stops at 4.1).
#define RT_GL_EXT_FUNCTIONS(X)                                                                                         \
    X(glGenBuffers, PFNGLGENBUFFERSPROC)                                                                               \
    X(glDeleteBuffers, PFNGLDELETEBUFFERSPROC)                                                                         \
    X(glBindBuffer, PFNGLBINDBUFFERPROC)                                                                               \
    X(glBindBufferBase, PFNGLBINDBUFFERBASEPROC)                                                                       \
    X(glBufferData, PFNGLBUFFERDATAPROC)                                                                               \
    X(glBufferSubData, PFNGLBUFFERSUBDATAPROC)                                                                         \
    X(glGetBufferSubData, PFNGLGETBUFFERSUBDATAPROC)                                                                   \
    X(glTexBuffer, PFNGLTEXBUFFERPROC)                                                                                 \
    X(glCreateShader, PFNGLCREATESHADERPROC)                                                                           \
    X(glShaderSource, PFNGLSHADERSOURCEPROC)                                                                           \
    X(glCompileShader, PFNGLCOMPILESHADERPROC)                                                                         \
    X(glGetShaderiv, PFNGLGETSHADERIVPROC)                                                                             \
    X(glGetShaderInfoLog, PFNGLGETSHADERINFOLOGPROC)                                                                   \
    X(glDeleteShader, PFNGLDELETESHADERPROC)                                                                           \
    X(glCreateProgram, PFNGLCREATEPROGRAMPROC)                                                                         \
    X(glAttachShader, PFNGLATTACHSHADERPROC)                                                                           \
    X(glLinkProgram, PFNGLLINKPROGRAMPROC)                                                                             \
    X(glGetProgramiv, PFNGLGETPROGRAMIVPROC)                                                                           \
    X(glGetProgramInfoLog, PFNGLGETPROGRAMINFOLOGPROC)                                                                 \
    X(glUseProgram, PFNGLUSEPROGRAMPROC)                                                                               \
    X(glDeleteProgram, PFNGLDELETEPROGRAMPROC)                                                                         \
    X(glGetUniformLocation, PFNGLGETUNIFORMLOCATIONPROC)                                                               \
    X(glUniform1i, PFNGLUNIFORM1IPROC)                                                                                 \
    X(glUniform2i, PFNGLUNIFORM2IPROC)                                                                                 \
    X(glUniform1f, PFNGLUNIFORM1FPROC)                                                                                 \
    X(glUniform2f, PFNGLUNIFORM2FPROC)                                                                                 \
    X(glUniform3f, PFNGLUNIFORM3FPROC)                                                                                 \
    X(glGenVertexArrays, PFNGLGENVERTEXARRAYSPROC)                                                                     \
    X(glDeleteVertexArrays, PFNGLDELETEVERTEXARRAYSPROC)                                                               \
    X(glBindVertexArray, PFNGLBINDVERTEXARRAYPROC)                                                                     \
    X(glGetUniformBlockIndex, PFNGLGETUNIFORMBLOCKINDEXPROC)                                                           \
    X(glUniformBlockBinding, PFNGLUNIFORMBLOCKBINDINGPROC)                                                             \
    X(glDrawBuffers, PFNGLDRAWBUFFERSPROC)                                                                             \
    X(glGenFramebuffers, PFNGLGENFRAMEBUFFERSPROC)                                                                     \
    X(glDeleteFramebuffers, PFNGLDELETEFRAMEBUFFERSPROC)                                                               \
    X(glBindFramebuffer, PFNGLBINDFRAMEBUFFERPROC)                                                                     \
    X(glFramebufferRenderbuffer, PFNGLFRAMEBUFFERRENDERBUFFERPROC)                                                     \
    X(glCheckFramebufferStatus, PFNGLCHECKFRAMEBUFFERSTATUSPROC)                                                       \
    X(glBlitFramebuffer, PFNGLBLITFRAMEBUFFERPROC)                                                                     \
    X(glGenRenderbuffers, PFNGLGENRENDERBUFFERSPROC)                                                                   \
    X(glDeleteRenderbuffers, PFNGLDELETERENDERBUFFERSPROC)                                                             \
    X(glBindRenderbuffer, PFNGLBINDRENDERBUFFERPROC)                                                                   \
    X(glRenderbufferStorage, PFNGLRENDERBUFFERSTORAGEPROC)

// How every table fills an entry: `missing` collects the names the context lacks, so
// that one GlError names them all.
template<class Function>
void resolveGlFunction(Function &function, const GlProcResolver &resolve, const char *name, std::string &missing)
{
    function = reinterpret_cast<Function>(resolve(name));
    if (!function)
        missing += missing.empty() ? name : std::string(", ") + name;
}

struct GlFunctions {
    // Resolves every entry point with the context current. Throws GlError naming the
    // ones the context lacks.
    explicit GlFunctions(const GlProcResolver &resolve);

    // Throws GlError "<what>: GL_INVALID_OPERATION" (say) when the GL error flag is set.
    void check(const char *what) const;

// NOLINTBEGIN(bugprone-macro-parentheses): the arguments are names to declare, not expressions
#define RT_GL1_MEMBER(name) decltype(&::name) name = nullptr;
#define RT_GL_EXT_MEMBER(name, type) type name = nullptr;
    RT_GL1_FUNCTIONS(RT_GL1_MEMBER)
    RT_GL_EXT_FUNCTIONS(RT_GL_EXT_MEMBER)
#undef RT_GL1_MEMBER
#undef RT_GL_EXT_MEMBER
    // NOLINTEND(bugprone-macro-parentheses)
};

} // namespace rt
