// The programs' version for --version: the CMake project version, and the git revision
// the build was configured from where it was configured from a git checkout.
#pragma once

#include <string>

namespace rt {

// e.g. "1.0.0 (git 60be89e)" or "1.0.0".
std::string versionText();

} // namespace rt
