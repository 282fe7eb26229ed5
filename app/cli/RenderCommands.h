// The headless commands of the contract: --render (GLSL through EGL or OSMesa) and
// --reference (CPU). Each returns the process exit status: 0 done, 2 refused scene or
// bad arguments, 1 any other failure; the one message goes to stderr.
#pragma once

#include "cli/CommandLine.h"

namespace rt {

int runRender(const CliOptions &options);
int runReference(const CliOptions &options);

} // namespace rt
