// SystemFacts.h where the platform folder has no implementation of its own: the desktop
// systems without X11 or Wayland variables (Windows, macOS) always have a display; the
// rest is unknown, and the callers do without (the data directory is the source tree's,
// benchmark reports say "unknown").
#include "platform/SystemFacts.h"

namespace rt::platform {

std::string runningProgramPath()
{
    return {};
}

bool hasDisplay()
{
    return true;
}

std::string cpuModel()
{
    return "unknown CPU";
}

std::string loadAverage()
{
    return "unknown";
}

long long peakResidentKilobytes()
{
    return -1;
}

} // namespace rt::platform
