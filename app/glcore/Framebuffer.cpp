#include "glcore/Framebuffer.h"

#include <string>

namespace rt {

namespace {

GlRenderbuffer renderbuffer(const GlFunctions &gl, GLenum format, int width, int height)
{
    GlRenderbuffer buffer(gl);
    gl.glBindRenderbuffer(GL_RENDERBUFFER, buffer.name());
    gl.glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
    gl.glBindRenderbuffer(GL_RENDERBUFFER, 0);
    return buffer;
}

} // namespace

Framebuffer::Framebuffer(const GlFunctions &gl, int width, int height, GLenum colorFormat, DepthStencil depthStencil,
    GLenum secondColorFormat)
    : m_color(renderbuffer(gl, colorFormat, width, height))
    , m_framebuffer(gl)
    , m_width(width)
    , m_height(height)
{
    gl.glBindFramebuffer(GL_FRAMEBUFFER, m_framebuffer.name());
    gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, m_color.name());
    if (secondColorFormat != GL_NONE) {
        m_secondColor = renderbuffer(gl, secondColorFormat, width, height);
        gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER, m_secondColor.name());
        const GLenum both[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
        gl.glDrawBuffers(2, both);
    }
    if (depthStencil == DepthStencil::Depth24Stencil8) {
        m_depthStencil = renderbuffer(gl, GL_DEPTH24_STENCIL8, width, height);
        gl.glFramebufferRenderbuffer(
            GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, m_depthStencil.name());
    }
    const GLenum status = gl.glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        throw GlError("the " + std::to_string(width) + "x" + std::to_string(height)
            + " framebuffer is incomplete (status " + std::to_string(status) + ")");
    gl.check("creating the framebuffer");
}

} // namespace rt
