// EGL context on Mesa's surfaceless platform (no X, no DRM device needed); on a
// machine with a GPU driver it falls back to the EGL device platform.
#pragma once

#include "context/HeadlessContext.h"

namespace rt {

class EglContext final : public HeadlessContext {
public:
    explicit EglContext(GlProfile profile);
    ~EglContext() override;

    void makeCurrent() override;
    void doneCurrent() override;
    GlProcResolver resolver() const override;
    Backend backend() const override { return Backend::Egl; }

private:
    void *m_display = nullptr; // EGLDisplay, kept opaque so EGL headers stay out of users
    void *m_context = nullptr; // EGLContext
};

} // namespace rt
