// What the program asks of the system it runs on besides GL and files: where the running
// program is, whether there is a display to open a window on, and the machine's CPU and
// load for benchmark reports. Each answer may be "unknown"; the callers do without.
// Implementations: posix/ (Linux's /proc, X11 and Wayland variables) and fallback/.
#pragma once

#include <string>

namespace rt::platform {

// The running program's file, absolute; empty where the system does not say.
std::string runningProgramPath();

// Whether a window can open: on Linux a DISPLAY (X11) or WAYLAND_DISPLAY is set.
bool hasDisplay();

// The CPU's model name (e.g. "AMD EPYC"), or "unknown CPU".
std::string cpuModel();

// The 1-minute load average as the system prints it, or "unknown".
std::string loadAverage();

// The process's peak resident memory so far in kilobytes, or -1 where the system does
// not say.
long long peakResidentKilobytes();

} // namespace rt::platform
