// A headless context through Qt's own QOffscreenSurface and QOpenGLContext: the path
// Windows and macOS have, where there is no EGL or OSMesa. The renderers draw into their
// own FBOs, as with the other backends.
//
// Qt's contexts need a platform plugin that makes OpenGL contexts: under X (or Xvfb) xcb
// does; Qt's `offscreen` platform makes none on Linux, and xcb without a display would
// abort the program. Both are refused with one GlContextError instead.
#pragma once

#include "context/HeadlessContext.h"

#include <memory>

class QGuiApplication;
class QOffscreenSurface;
class QOpenGLContext;

namespace rt {

class QtContext final : public HeadlessContext {
public:
    explicit QtContext(GlProfile profile);
    ~QtContext() override;

    void makeCurrent() override;
    void doneCurrent() override;
    GlProcResolver resolver() const override;
    Backend backend() const override { return Backend::Qt; }

private:
    std::unique_ptr<QGuiApplication> m_application; // made here when the program runs none
    std::unique_ptr<QOffscreenSurface> m_surface;
    std::unique_ptr<QOpenGLContext> m_context;
};

} // namespace rt
