#include "program/DataDirectory.h"

#include "platform/SystemFacts.h"

#include <filesystem>
#include <system_error>

namespace fs = std::filesystem;

namespace rt {

namespace {

// <prefix>/share/raytrace for the running program at <prefix>/bin/<name>; empty if the
// program does not sit in such a tree (or the system does not say where it is). Asked of
// the system, so it works before (or without) a QCoreApplication, in the tests and the
// fuzz targets too.
std::string installedDataDirectory()
{
    const fs::path program = platform::runningProgramPath();
    if (program.empty())
        return {};
    std::error_code ec;
    const fs::path share = program.parent_path().parent_path() / "share" / "raytrace";
    return fs::is_directory(share / "skyboxes", ec) ? share.string() : std::string();
}

} // namespace

std::string dataDirectory()
{
    static const std::string directory = [] {
        const std::string installed = installedDataDirectory();
        return installed.empty() ? std::string(RT_SOURCE_DATA_DIR) : installed;
    }();
    return directory;
}

} // namespace rt
