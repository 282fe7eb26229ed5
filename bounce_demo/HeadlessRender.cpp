#include "HeadlessRender.h"

#include "FrameReadback.h"

#include <string>

namespace rt::bounce {

namespace {

// The FBO and its two renderbuffers, deleted however the frame ends.
class Framebuffer {
public:
    Framebuffer(const FixedFunctionGl &gl, int width, int height)
        : m_gl(gl)
    {
        gl.glGenRenderbuffers(2, m_renderbuffers);
        gl.glBindRenderbuffer(GL_RENDERBUFFER, m_renderbuffers[0]);
        gl.glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
        gl.glBindRenderbuffer(GL_RENDERBUFFER, m_renderbuffers[1]);
        gl.glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
        gl.glBindRenderbuffer(GL_RENDERBUFFER, 0);
        gl.glGenFramebuffers(1, &m_framebuffer);
        gl.glBindFramebuffer(GL_FRAMEBUFFER, m_framebuffer);
        gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, m_renderbuffers[0]);
        gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, m_renderbuffers[1]);
        const GLenum status = gl.glCheckFramebufferStatus(GL_FRAMEBUFFER);
        if (status != GL_FRAMEBUFFER_COMPLETE) {
            release();
            throw GlFunctionError("the " + std::to_string(width) + "x" + std::to_string(height)
                + " framebuffer is incomplete (status " + std::to_string(status) + ")");
        }
        gl.checkError("creating the framebuffer");
    }
    ~Framebuffer() { release(); }
    Framebuffer(const Framebuffer &) = delete;
    Framebuffer &operator=(const Framebuffer &) = delete;

private:
    void release()
    {
        m_gl.glBindFramebuffer(GL_FRAMEBUFFER, 0);
        m_gl.glDeleteFramebuffers(1, &m_framebuffer);
        m_gl.glDeleteRenderbuffers(2, m_renderbuffers);
        m_framebuffer = 0;
        m_renderbuffers[0] = m_renderbuffers[1] = 0;
    }

    const FixedFunctionGl &m_gl;
    GLuint m_framebuffer = 0;
    GLuint m_renderbuffers[2] = {};
};

} // namespace

Image renderOffscreen(const FixedFunctionGl &gl, int width, int height, const std::function<void()> &draw)
{
    Framebuffer framebuffer(gl, width, height);
    draw();
    return readColorBuffer(gl, width, height);
}

Image renderFrame(const FrameRequest &request)
{
    const auto context = createHeadlessContext(request.backend, GlProfile::Compatibility45);
    const FixedFunctionGl gl(context->resolver());
    BounceScene scene(request.scene);
    scene.TimerFunc(request.time);
    scene.init(gl);
    Image image
        = renderOffscreen(gl, request.width, request.height, [&] { scene.display(request.width, request.height); });
    scene.release();
    return image;
}

} // namespace rt::bounce
