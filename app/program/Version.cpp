#include "program/Version.h"

namespace rt {

std::string versionText()
{
    const std::string revision = RT_GIT_REVISION;
    return std::string(RT_VERSION) + (revision.empty() ? "" : " (git " + revision + ")");
}

} // namespace rt
