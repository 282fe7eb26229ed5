#include "context/HeadlessContext.h"

#include "context/EglContext.h"
#include "context/OsMesaContext.h"

namespace rt {

std::unique_ptr<HeadlessContext> createHeadlessContext(Backend backend, GlProfile profile)
{
    if (backend == Backend::OsMesa)
        return std::make_unique<OsMesaContext>(profile);
    return std::make_unique<EglContext>(profile);
}

std::optional<Backend> parseBackend(const std::string &name)
{
    if (name == "egl")
        return Backend::Egl;
    if (name == "osmesa")
        return Backend::OsMesa;
    return std::nullopt;
}

std::string backendName(Backend backend)
{
    return backend == Backend::OsMesa ? "osmesa" : "egl";
}

} // namespace rt
