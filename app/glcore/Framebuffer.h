// An owned framebuffer object: the one off-screen render target of the project, for
// the ray tracer's float images (GL_RGBA32F colour) and bounce_demo's headless frames
// (GL_RGBA8 colour with depth and stencil). It and its renderbuffers are deleted when
// it goes, however the frame ends.
#pragma once

#include "glcore/GlObjects.h"

namespace rt {

class Framebuffer {
public:
    enum class DepthStencil { None, Depth24Stencil8 };

    // A complete width x height framebuffer with one colour renderbuffer of
    // colorFormat, left bound as GL_FRAMEBUFFER. With a secondColorFormat (not GL_NONE)
    // a second colour renderbuffer is GL_COLOR_ATTACHMENT1 and draws write both (the
    // tracer's per-pixel flags, GL_R8UI). Throws GlError when it is incomplete.
    Framebuffer(const GlFunctions &gl, int width, int height, GLenum colorFormat,
        DepthStencil depthStencil = DepthStencil::None, GLenum secondColorFormat = GL_NONE);

    GLuint name() const { return m_framebuffer.name(); }
    int width() const { return m_width; }
    int height() const { return m_height; }

private:
    GlRenderbuffer m_color;
    GlRenderbuffer m_secondColor;
    GlRenderbuffer m_depthStencil;
    GlFramebufferName m_framebuffer;
    int m_width;
    int m_height;
};

} // namespace rt
