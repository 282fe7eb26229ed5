#include "context/OsMesaContext.h"

#include <GL/osmesa.h>

namespace rt {

OsMesaContext::OsMesaContext(GlProfile profile)
    : m_buffer(std::size_t {4} * 4 * 4) // 4 x 4 RGBA8
{
    const int profileValue = profile == GlProfile::Core45 ? OSMESA_CORE_PROFILE : OSMESA_COMPAT_PROFILE;
    const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 8, OSMESA_PROFILE,
        profileValue, OSMESA_CONTEXT_MAJOR_VERSION, 4, OSMESA_CONTEXT_MINOR_VERSION, 5, 0};
    OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
    if (!context)
        throw GlContextError("OSMesa: cannot create an OpenGL 4.5 context");
    m_context = context;
    makeCurrent();
}

OsMesaContext::~OsMesaContext()
{
    OSMesaDestroyContext(static_cast<OSMesaContext>(m_context));
}

void OsMesaContext::makeCurrent()
{
    // OSMesa needs a colour buffer to be current; the renderers draw to their own FBOs.
    if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(m_context), m_buffer.data(), GL_UNSIGNED_BYTE, 4, 4))
        throw GlContextError("OSMesa: cannot make the context current");
}

void OsMesaContext::doneCurrent()
{
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
}

GlProcResolver OsMesaContext::resolver() const
{
    return [](const char *name) { return reinterpret_cast<GlProc>(OSMesaGetProcAddress(name)); };
}

} // namespace rt
