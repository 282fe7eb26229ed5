#include "context/EglContext.h"

#include "glcore/GlVersion.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstring>
#include <string>

namespace rt {

namespace {

std::string eglErrorName(EGLint error)
{
    switch (error) {
    case EGL_NOT_INITIALIZED:
        return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
        return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
        return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
        return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
        return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
        return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY:
        return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
        return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER:
        return "EGL_BAD_PARAMETER";
    default:
        return "EGL error " + std::to_string(error);
    }
}

bool hasExtension(const char *extensions, const char *name)
{
    if (!extensions)
        return false;
    const std::size_t length = std::strlen(name);
    for (const char *p = std::strstr(extensions, name); p; p = std::strstr(p + length, name)) {
        if ((p == extensions || p[-1] == ' ') && (p[length] == ' ' || p[length] == '\0'))
            return true;
    }
    return false;
}

// Surfaceless Mesa first (llvmpipe with no X); then the first EGL device (a GPU
// driver's headless path), as the NVIDIA machines offer it.
EGLDisplay openHeadlessDisplay()
{
    const char *clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    auto getPlatformDisplay
        = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!getPlatformDisplay)
        return EGL_NO_DISPLAY;
    if (hasExtension(clientExtensions, "EGL_MESA_platform_surfaceless")) {
        EGLDisplay display = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        if (display != EGL_NO_DISPLAY)
            return display;
    }
    if (hasExtension(clientExtensions, "EGL_EXT_platform_device")) {
        auto queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
        EGLDeviceEXT device = nullptr;
        EGLint count = 0;
        if (queryDevices && queryDevices(1, &device, &count) && count > 0)
            return getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
    }
    return EGL_NO_DISPLAY;
}

// The version of the context EGL makes when no version is asked for: what the system
// offers, for the message that refuses it.
GlVersion defaultContextVersion(EGLDisplay display)
{
    EGLContext context = eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, nullptr);
    if (context == EGL_NO_CONTEXT || !eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context))
        return {};
    const GlVersion version
        = currentGlVersion([](const char *name) { return reinterpret_cast<GlProc>(eglGetProcAddress(name)); });
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display, context);
    return version;
}

} // namespace

EglContext::EglContext(GlProfile profile)
{
    EGLDisplay display = openHeadlessDisplay();
    EGLint major = 0, minor = 0;
    if (display == EGL_NO_DISPLAY || !eglInitialize(display, &major, &minor))
        throw GlContextError(
            "EGL: no headless display (surfaceless or device platform): " + eglErrorName(eglGetError()));
    m_display = display;
    if (!eglBindAPI(EGL_OPENGL_API)) {
        eglTerminate(display);
        throw GlContextError("EGL: desktop OpenGL is not available: " + eglErrorName(eglGetError()));
    }
    const EGLint profileBit = profile == GlProfile::Core ? EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT
                                                         : EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT;
    EGLContext context = EGL_NO_CONTEXT;
    for (const GlVersion version : tracerContextVersions) {
        const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION, version.major, EGL_CONTEXT_MINOR_VERSION, version.minor,
            EGL_CONTEXT_OPENGL_PROFILE_MASK, profileBit, EGL_NONE};
        context = eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
        if (context != EGL_NO_CONTEXT)
            break;
    }
    if (context == EGL_NO_CONTEXT) {
        const EGLint error = eglGetError();
        const GlVersion offered = defaultContextVersion(display);
        eglTerminate(display);
        throw GlContextError("EGL: " + glVersionRefusal(offered) + " (" + eglErrorName(error) + ")");
    }
    m_context = context;
    makeCurrent();
}

EglContext::~EglContext()
{
    eglMakeCurrent(m_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(m_display, m_context);
    eglTerminate(m_display);
}

void EglContext::makeCurrent()
{
    if (!eglMakeCurrent(m_display, EGL_NO_SURFACE, EGL_NO_SURFACE, m_context))
        throw GlContextError("EGL: cannot make the context current: " + eglErrorName(eglGetError()));
}

// Releasing matters: one thread may have one current context under GLVND, and a Qt
// GLX context on the same thread fails with BadAccess while this one is current.
void EglContext::doneCurrent()
{
    eglMakeCurrent(m_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
}

GlProcResolver EglContext::resolver() const
{
    return [](const char *name) { return reinterpret_cast<GlProc>(eglGetProcAddress(name)); };
}

} // namespace rt
