// How a GL function table finds its entry points: the one thing every GL context
// provider (EGL, OSMesa, Qt's QOpenGLContext) offers in its own way.
#pragma once

#include <functional>

namespace rt {

using GlProc = void (*)();
using GlProcResolver = std::function<GlProc(const char *name)>;

} // namespace rt
