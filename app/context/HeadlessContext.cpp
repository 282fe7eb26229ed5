#include "context/HeadlessContext.h"

#include "context/EglContext.h"
#include "context/OsMesaContext.h"
#include "context/QtContext.h"

#include <array>

namespace rt {

namespace {

std::unique_ptr<HeadlessContext> createOne(Backend backend, GlProfile profile)
{
    switch (backend) {
    case Backend::OsMesa:
        return std::make_unique<OsMesaContext>(profile);
    case Backend::Qt:
        return std::make_unique<QtContext>(profile);
    case Backend::Egl:
    case Backend::FirstAvailable:
        break;
    }
    return std::make_unique<EglContext>(profile);
}

} // namespace

std::unique_ptr<HeadlessContext> createHeadlessContext(Backend backend, GlProfile profile)
{
    if (backend != Backend::FirstAvailable)
        return createOne(backend, profile);
    // EGL first (no display needed, and it reaches a GPU's driver), then OSMesa (no
    // display, always llvmpipe), then Qt's, which needs a display but is the one a
    // system without Mesa's headless libraries has.
    std::string reasons;
    for (const Backend each : {Backend::Egl, Backend::OsMesa, Backend::Qt}) {
        try {
            return createOne(each, profile);
        } catch (const GlContextError &e) {
            reasons += (reasons.empty() ? "" : "; ") + std::string(e.what());
        }
    }
    throw GlContextError("no backend made one: " + reasons);
}

std::optional<Backend> parseBackend(const std::string &name)
{
    if (name == "egl")
        return Backend::Egl;
    if (name == "osmesa")
        return Backend::OsMesa;
    if (name == "qt")
        return Backend::Qt;
    return std::nullopt;
}

std::string backendName(Backend backend)
{
    switch (backend) {
    case Backend::Egl:
        return "egl";
    case Backend::OsMesa:
        return "osmesa";
    case Backend::Qt:
        return "qt";
    case Backend::FirstAvailable:
        break;
    }
    return "first available";
}

} // namespace rt
