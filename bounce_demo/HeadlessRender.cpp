#include "HeadlessRender.h"

#include "glcore/Framebuffer.h"
#include "glcore/Readback.h"

namespace rt::bounce {

Image renderOffscreen(const FixedFunctionGl &gl, int width, int height, const std::function<void()> &draw)
{
    const Framebuffer framebuffer(gl, width, height, GL_RGBA8, Framebuffer::DepthStencil::Depth24Stencil8);
    draw();
    return readColorBuffer(gl, width, height);
}

Image renderFrame(const FrameRequest &request)
{
    const auto context = createHeadlessContext(request.backend, GlProfile::Compatibility);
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
