// SystemFacts.h on POSIX systems, read where Linux keeps them (/proc); on a POSIX system
// without /proc each answer is the "unknown" one.
#include "platform/SystemFacts.h"

#include <sys/resource.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace rt::platform {

std::string runningProgramPath()
{
    std::error_code ec;
    const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", ec);
    return ec ? std::string() : program.string();
}

bool hasDisplay()
{
    const char *x11 = std::getenv("DISPLAY");
    const char *wayland = std::getenv("WAYLAND_DISPLAY");
    return (x11 && *x11) || (wayland && *wayland);
}

std::string cpuModel()
{
    std::ifstream cpuinfo("/proc/cpuinfo");
    for (std::string line; std::getline(cpuinfo, line);) {
        if (line.rfind("model name", 0) == 0) {
            const std::size_t colon = line.find(':');
            const std::size_t first = line.find_first_not_of(" \t", colon + 1);
            const std::size_t last = line.find_last_not_of(" \t\r");
            if (colon != std::string::npos && first != std::string::npos)
                return line.substr(first, last - first + 1);
        }
    }
    return "unknown CPU";
}

std::string loadAverage()
{
    std::ifstream loadavg("/proc/loadavg");
    std::string oneMinute;
    return loadavg >> oneMinute ? oneMinute : std::string("unknown");
}

long long peakResidentKilobytes()
{
    rusage usage {};
    if (getrusage(RUSAGE_SELF, &usage) != 0)
        return -1;
    return usage.ru_maxrss; // kilobytes on Linux
}

} // namespace rt::platform
