#include "skybox/SkyboxLoader.h"

#include "image/ImageFile.h"
#include "program/DataDirectory.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

namespace fs = std::filesystem;

namespace rt {

namespace {

// The face file named `face` (any extension) in folder; empty when there is none.
// Several candidates (px.png and px.bmp): the alphabetically first, so the choice is stable.
std::string findFaceFile(const fs::path &folder, const std::string &face)
{
    std::vector<std::string> candidates;
    std::error_code ec;
    for (const auto &entry : fs::directory_iterator(folder, ec)) {
        if (entry.is_regular_file(ec) && entry.path().stem() == face && entry.path().has_extension())
            candidates.push_back(entry.path().string());
    }
    std::sort(candidates.begin(), candidates.end());
    return candidates.empty() ? std::string() : candidates.front();
}

bool holdsFaces(const fs::path &folder)
{
    std::error_code ec;
    return fs::is_directory(folder, ec) && !findFaceFile(folder, cubeMapFaceNames[0]).empty();
}

} // namespace

std::string bundledSkyboxRoot()
{
    if (const char *overrideDir = std::getenv("RAYTRACE_SKYBOX_DIR"); overrideDir && *overrideDir)
        return overrideDir;
    return dataDirectory() + "/skyboxes";
}

std::vector<std::string> bundledSkyboxNames()
{
    std::vector<std::string> names;
    std::error_code ec;
    for (const auto &entry : fs::directory_iterator(bundledSkyboxRoot(), ec)) {
        if (holdsFaces(entry.path()))
            names.push_back(entry.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

std::optional<std::string> findSkyboxFolder(const std::string &value, const std::string &baseDir)
{
    if (value.empty())
        return std::nullopt;
    std::error_code ec;
    const fs::path relative = fs::path(baseDir) / value;
    if (fs::is_directory(relative, ec))
        return relative.string();
    // A bundled name is a plain folder name: no separators, no "..", so a scene cannot
    // reach outside skyboxes/ through it.
    if (value.find('/') == std::string::npos && value != "." && value != "..") {
        const fs::path bundled = fs::path(bundledSkyboxRoot()) / value;
        if (fs::is_directory(bundled, ec))
            return bundled.string();
    }
    return std::nullopt;
}

CubeMap loadCubeMap(const std::string &folder, ImageBudget &budget)
{
    CubeMap cube;
    cube.folder = folder;
    for (std::size_t i = 0; i < cubeMapFaceNames.size(); ++i) {
        const std::string file = findFaceFile(folder, cubeMapFaceNames[i]);
        if (file.empty())
            throw ImageError("skybox " + folder + " has no face image " + cubeMapFaceNames[i] + ".*");
        Image face = readImage(file, budget);
        if (face.width != face.height)
            throw ImageError("skybox face " + file + " is " + std::to_string(face.width) + "x"
                + std::to_string(face.height) + ", not square");
        if (i > 0 && face.width != cube.faces[0].width)
            throw ImageError("skybox face " + file + " is " + std::to_string(face.width) + " pixels wide, but "
                + cubeMapFaceNames[0] + " is " + std::to_string(cube.faces[0].width));
        cube.faces[i] = std::move(face);
    }
    return cube;
}

} // namespace rt

namespace rt {

CubeMap loadCubeMap(const std::string &folder, int maxSide)
{
    const long long faceTexels = static_cast<long long>(maxSide) * maxSide;
    ImageBudget budget({maxSide, 6 * faceTexels, 6 * ImageBudget::defaultMaxFileBytes, ImageBudget::defaultMaxTime});
    return loadCubeMap(folder, budget);
}

} // namespace rt
