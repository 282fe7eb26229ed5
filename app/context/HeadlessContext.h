// Headless GL contexts: EGL surfaceless and OSMesa, neither needing X, and Qt's own
// QOffscreenSurface (context/QtContext), which needs a platform with OpenGL (X here; what
// Windows and macOS have). Each asks for the tracer's OpenGL versions, highest first,
// and refuses one below 4.1 core (glcore/GlVersion).
//
// A context here has no default framebuffer worth using: renderers draw into their
// own FBO. Every GL function must be resolved through resolver(): with OSMesa the
// gl* symbols on the link line go to GLVND's stub and silently do nothing
// (see docs/headless-gl.md).
#pragma once

#include "context/GlProcResolver.h"

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

namespace rt {

// FirstAvailable tries Egl, OsMesa and Qt in that order and keeps the first context made
// (what the command line does without --backend); a context's backend() is one of the three.
enum class Backend { Egl, OsMesa, Qt, FirstAvailable };
enum class GlProfile { Core, Compatibility };

// No context could be created or made current; what() says which backend and why.
class GlContextError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class HeadlessContext {
public:
    virtual ~HeadlessContext() = default;
    HeadlessContext(const HeadlessContext &) = delete;
    HeadlessContext &operator=(const HeadlessContext &) = delete;

    virtual void makeCurrent() = 0;
    virtual void doneCurrent() = 0;
    virtual GlProcResolver resolver() const = 0;
    virtual Backend backend() const = 0;

protected:
    HeadlessContext() = default;
};

// Creates the context and makes it current on the calling thread. Throws GlContextError
// (for FirstAvailable, with every backend's reason).
std::unique_ptr<HeadlessContext> createHeadlessContext(Backend backend, GlProfile profile);

// "egl" / "osmesa" / "qt"; empty for anything else.
std::optional<Backend> parseBackend(const std::string &name);
// "egl" / "osmesa" / "qt"; "first available" for FirstAvailable.
std::string backendName(Backend backend);

} // namespace rt
