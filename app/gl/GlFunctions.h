// The OpenGL 4.5 core entry points the renderer uses, resolved through the current
// context's GlProcResolver (EGL, OSMesa or Qt). Calls never go through the gl* symbols
// on the link line: with OSMesa those reach GLVND's stub and silently do nothing.
//
// Internal to app/gl: it includes the system GL headers, which must stay out of files
// that also include Qt's (RayRenderer.h only forward-declares GlFunctions).
#pragma once

#include "context/GlProcResolver.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <stdexcept>
#include <string>

namespace rt {

class GlError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The OpenGL 1.x functions have prototypes but no PFN typedefs in glext.h.
using PFNGLGETSTRINGPROC_RT = const GLubyte *(APIENTRYP)(GLenum);
using PFNGLGETERRORPROC_RT = GLenum(APIENTRYP)();
using PFNGLGETINTEGERVPROC_RT = void(APIENTRYP)(GLenum, GLint *);
using PFNGLVIEWPORTPROC_RT = void(APIENTRYP)(GLint, GLint, GLsizei, GLsizei);
using PFNGLDRAWARRAYSPROC_RT = void(APIENTRYP)(GLenum, GLint, GLsizei);
using PFNGLFINISHPROC_RT = void(APIENTRYP)();
using PFNGLREADPIXELSPROC_RT = void(APIENTRYP)(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void *);
using PFNGLPIXELSTOREIPROC_RT = void(APIENTRYP)(GLenum, GLint);
using PFNGLGENTEXTURESPROC_RT = void(APIENTRYP)(GLsizei, GLuint *);
using PFNGLDELETETEXTURESPROC_RT = void(APIENTRYP)(GLsizei, const GLuint *);
using PFNGLBINDTEXTUREPROC_RT = void(APIENTRYP)(GLenum, GLuint);
using PFNGLTEXIMAGE2DPROC_RT
    = void(APIENTRYP)(GLenum, GLint, GLint, GLsizei, GLsizei, GLint, GLenum, GLenum, const void *);
using PFNGLTEXPARAMETERIPROC_RT = void(APIENTRYP)(GLenum, GLenum, GLint);
using PFNGLDISABLEPROC_RT = void(APIENTRYP)(GLenum);
using PFNGLENABLEPROC_RT = void(APIENTRYP)(GLenum);
using PFNGLBLENDFUNCPROC_RT = void(APIENTRYP)(GLenum, GLenum);

#define RT_GL_FUNCTIONS(X)                                                                                             \
    X(PFNGLGETSTRINGPROC_RT, GetString)                                                                                \
    X(PFNGLGETERRORPROC_RT, GetError)                                                                                  \
    X(PFNGLGETINTEGERVPROC_RT, GetIntegerv)                                                                            \
    X(PFNGLVIEWPORTPROC_RT, Viewport)                                                                                  \
    X(PFNGLDRAWARRAYSPROC_RT, DrawArrays)                                                                              \
    X(PFNGLFINISHPROC_RT, Finish)                                                                                      \
    X(PFNGLREADPIXELSPROC_RT, ReadPixels)                                                                              \
    X(PFNGLPIXELSTOREIPROC_RT, PixelStorei)                                                                            \
    X(PFNGLGENTEXTURESPROC_RT, GenTextures)                                                                            \
    X(PFNGLDELETETEXTURESPROC_RT, DeleteTextures)                                                                      \
    X(PFNGLBINDTEXTUREPROC_RT, BindTexture)                                                                            \
    X(PFNGLTEXIMAGE2DPROC_RT, TexImage2D)                                                                              \
    X(PFNGLTEXPARAMETERIPROC_RT, TexParameteri)                                                                        \
    X(PFNGLDISABLEPROC_RT, Disable)                                                                                    \
    X(PFNGLENABLEPROC_RT, Enable)                                                                                      \
    X(PFNGLBLENDFUNCPROC_RT, BlendFunc)                                                                                \
    X(PFNGLBLENDCOLORPROC, BlendColor)                                                                                 \
    X(PFNGLUNIFORM1UIPROC, Uniform1ui)                                                                                 \
    X(PFNGLTEXBUFFERPROC, TexBuffer)                                                                                   \
    X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                                                                           \
    X(PFNGLCREATESHADERPROC, CreateShader)                                                                             \
    X(PFNGLSHADERSOURCEPROC, ShaderSource)                                                                             \
    X(PFNGLCOMPILESHADERPROC, CompileShader)                                                                           \
    X(PFNGLGETSHADERIVPROC, GetShaderiv)                                                                               \
    X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                                                                     \
    X(PFNGLDELETESHADERPROC, DeleteShader)                                                                             \
    X(PFNGLCREATEPROGRAMPROC, CreateProgram)                                                                           \
    X(PFNGLATTACHSHADERPROC, AttachShader)                                                                             \
    X(PFNGLLINKPROGRAMPROC, LinkProgram)                                                                               \
    X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                                                             \
    X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                                                                   \
    X(PFNGLUSEPROGRAMPROC, UseProgram)                                                                                 \
    X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                                                                           \
    X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                                                                 \
    X(PFNGLUNIFORM1IPROC, Uniform1i)                                                                                   \
    X(PFNGLUNIFORM1FPROC, Uniform1f)                                                                                   \
    X(PFNGLUNIFORM2FPROC, Uniform2f)                                                                                   \
    X(PFNGLUNIFORM2IPROC, Uniform2i)                                                                                   \
    X(PFNGLUNIFORM3FPROC, Uniform3f)                                                                                   \
    X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                                                                       \
    X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                                                                       \
    X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                                                                 \
    X(PFNGLGENBUFFERSPROC, GenBuffers)                                                                                 \
    X(PFNGLBINDBUFFERPROC, BindBuffer)                                                                                 \
    X(PFNGLBUFFERDATAPROC, BufferData)                                                                                 \
    X(PFNGLBINDBUFFERBASEPROC, BindBufferBase)                                                                         \
    X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                                                                           \
    X(PFNGLGETBUFFERSUBDATAPROC, GetBufferSubData)                                                                     \
    X(PFNGLDISPATCHCOMPUTEPROC, DispatchCompute)                                                                       \
    X(PFNGLMEMORYBARRIERPROC, MemoryBarrier)                                                                           \
    X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                                                                       \
    X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                                                                       \
    X(PFNGLFRAMEBUFFERTEXTURE2DPROC, FramebufferTexture2D)                                                             \
    X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)                                                         \
    X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                                                                 \
    X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer)

struct GlFunctions {
#define RT_GL_DECLARE(type, name) type name = nullptr;
    RT_GL_FUNCTIONS(RT_GL_DECLARE)
#undef RT_GL_DECLARE

    // Resolves every entry point; throws GlError naming the first one missing.
    explicit GlFunctions(const GlProcResolver &resolve);

    // Throws GlError "<what>: GL error 0x..." when the GL error flag is set.
    void check(const char *what) const;
};

} // namespace rt
