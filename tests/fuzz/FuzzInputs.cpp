#include "FuzzInputs.h"

#include "image/ImageFile.h"
#include "scene/SceneLoader.h"
#include "skybox/SkyboxLoader.h"

#include <QByteArray>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace fs = std::filesystem;
using namespace std::string_view_literals;

namespace rt::fuzz {

namespace {

// The extension a file of these bytes would have: the format its magic number names, as
// the image files a scene names have the extension of their format. Targa has no magic:
// it is also what bytes of no known format get, so that OpenImageIO's Targa reader fails
// and it tries every other reader in turn, the path a misnamed or hostile file takes.
std::string extensionFor(const std::uint8_t *data, std::size_t size)
{
    const auto startsWith = [&](std::string_view magic) {
        return size >= magic.size() && std::equal(magic.begin(), magic.end(), reinterpret_cast<const char *>(data));
    };
    if (startsWith("\x89PNG"))
        return "png";
    if (startsWith("BM"))
        return "bmp";
    if (startsWith("\xff\xd8"))
        return "jpg";
    if (startsWith("v/1\x01"))
        return "exr";
    if (startsWith("II*\0"sv) || startsWith("MM\0*"sv))
        return "tif";
    if (startsWith("#?"))
        return "hdr";
    if (startsWith("GIF8"))
        return "gif";
    if (startsWith("8BPS"))
        return "psd";
    if (startsWith("DDS "))
        return "dds";
    if (size >= 2 && data[0] == 'P' && data[1] >= '1' && data[1] <= '6')
        return "ppm";
    return "tga";
}

// The side limit of the fuzzed reads: the scene loader's limit works the same way at 4096,
// but a header claiming 4096 x 4096 would make each run allocate and clear ~0.5 GB, and
// the fuzzer crawl at a few runs a second.
constexpr int fuzzMaxSide = 64;

void writeFile(const fs::path &path, const std::uint8_t *data, std::size_t size)
{
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char *>(data), static_cast<std::streamsize>(size));
}

} // namespace

void loadSceneBytes(const std::uint8_t *data, std::size_t size, const std::string &baseDir)
{
    const QByteArray json(reinterpret_cast<const char *>(data), static_cast<int>(size));
    try {
        parseScene(json, "fuzz.json", baseDir);
    } catch (const SceneError &) {
        // Refused with a message: what a hostile file should get.
    }
}

void loadImageBytes(const std::uint8_t *data, std::size_t size, const std::string &scratchDir)
{
    const std::string extension = extensionFor(data, size);
    const fs::path folder(scratchDir);
    std::error_code ec;
    fs::remove_all(folder, ec);
    fs::create_directories(folder);
    const fs::path single = folder / ("image." + extension);
    writeFile(single, data, size);
    try {
        readImage(single.string(), fuzzMaxSide);
    } catch (const ImageError &) {
        // Refused with a message; as a cube map face it would be refused the same way.
        return;
    }
    fs::remove(single, ec);
    for (const char *face : cubeMapFaceNames)
        writeFile(folder / (std::string(face) + "." + extension), data, size);
    try {
        loadCubeMap(folder.string(), fuzzMaxSide);
    } catch (const ImageError &) {
        // Refused with a message.
    }
}

void loadObjBytes(const std::uint8_t *data, std::size_t size, const std::string &scratchDir)
{
    // The second mesh's transform mirrors (det < 0), so both ways round of a face are met.
    static const QByteArray scene = R"({ "version": 1,
        "camera": { "position": [0, 0, 5], "target": [0, 0, 0], "up": [0, 1, 0], "fov_y": 45 },
        "materials": { "m": { "phong_factor": 1, "eta": 0 } },
        "meshes": [ { "file": "mesh.obj", "material": "m" },
                    { "file": "mesh.obj", "material": "m",
                      "transform": { "matrix": [-2, 1, 0, 3,  0, 1, 0, 0,  0, 0, 0.5, -1,  0, 0, 0, 1] } } ] })";
    const fs::path folder(scratchDir);
    fs::create_directories(folder);
    writeFile(folder / "mesh.obj", data, size);
    try {
        parseScene(scene, "fuzz.json", scratchDir);
    } catch (const SceneError &) {
        // Refused with a message, naming the OBJ line where one is at fault.
    }
}

} // namespace rt::fuzz
