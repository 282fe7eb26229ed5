#include "context/OsMesaContext.h"

#include "glcore/GlVersion.h"

#include <GL/osmesa.h>

namespace rt {

namespace {

GlProc resolveOsMesa(const char *name)
{
    return reinterpret_cast<GlProc>(OSMesaGetProcAddress(name));
}

// The version of the context OSMesa makes when no version is asked for: what the system
// offers, for the message that refuses it.
GlVersion defaultContextVersion(std::vector<unsigned char> &buffer)
{
    OSMesaContext context = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
    if (!context || !OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, 4, 4))
        return {};
    const GlVersion version = currentGlVersion(resolveOsMesa);
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(context);
    return version;
}

} // namespace

OsMesaContext::OsMesaContext(GlProfile profile)
    : m_buffer(std::size_t {4} * 4 * 4) // 4 x 4 RGBA8
{
    const int profileValue = profile == GlProfile::Core ? OSMESA_CORE_PROFILE : OSMESA_COMPAT_PROFILE;
    OSMesaContext context = nullptr;
    for (const GlVersion version : tracerContextVersions) {
        const int attributes[]
            = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 8, OSMESA_PROFILE, profileValue,
                OSMESA_CONTEXT_MAJOR_VERSION, version.major, OSMESA_CONTEXT_MINOR_VERSION, version.minor, 0};
        context = OSMesaCreateContextAttribs(attributes, nullptr);
        if (context)
            break;
    }
    if (!context)
        throw GlContextError("OSMesa: " + glVersionRefusal(defaultContextVersion(m_buffer)));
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
    return resolveOsMesa;
}

} // namespace rt
