#include "generator/Catalogue.h"

#include "generator/CubeFace.h"
#include "generator/LakeSky.h"
#include "generator/OrientationPattern.h"
#include "generator/SunsetSky.h"
#include "generator/Textures.h"

#include "image/ImageFile.h"
#include "skybox/CubeMap.h"

#include <filesystem>

namespace rt::skygen {

namespace {

void makeParentFolder(const std::string &file)
{
    std::error_code ec;
    std::filesystem::create_directories(std::filesystem::path(file).parent_path(), ec);
    if (ec)
        throw ImageError("cannot create the folder for " + file + ": " + ec.message());
}

} // namespace

const std::vector<SkyboxSet> &skyboxSets()
{
    // lake is BMP, the course document's skybox format; the others are PNG, a third the size.
    static const std::vector<SkyboxSet> sets = {
        {"lake", "bmp", lakeSky},
        {"sunset", "png", sunsetSky},
        {"orientation", "png", orientationPattern},
    };
    return sets;
}

const std::vector<TextureSet> &textureSets()
{
    static const std::vector<TextureSet> textures = {
        {"checker", 1, checkerTexture},
        {"planet", 2, planetTexture},
    };
    return textures;
}

std::string faceFilePath(const SkyboxSet &set, const std::string &root, int face)
{
    return root + "/skyboxes/" + set.name + "/" + cubeMapFaceNames.at(face) + "." + set.extension;
}

std::string textureFilePath(const TextureSet &texture, const std::string &root)
{
    return root + "/scenes/textures/" + texture.name + ".png";
}

std::vector<std::string> writeSkyboxSet(const SkyboxSet &set, const std::string &root, int size)
{
    std::vector<std::string> written;
    for (int face = 0; face < cubeFaceCount; ++face) {
        const std::string path = faceFilePath(set, root, face);
        makeParentFolder(path);
        writeImage(path, renderCubeFace(set.model, face, size));
        written.push_back(path);
    }
    return written;
}

std::string writeTexture(const TextureSet &texture, const std::string &root, int width)
{
    const std::string path = textureFilePath(texture, root);
    makeParentFolder(path);
    writeImage(path, renderTexture(texture.model, width, width / texture.aspect));
    return path;
}

} // namespace rt::skygen
