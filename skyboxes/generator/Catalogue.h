// Every image the generator makes, where it goes, and how it is written.
#pragma once

#include "generator/Render.h"

#include <string>
#include <vector>

namespace rt::skygen {

// A bundled skybox: six faces <root>/skyboxes/<name>/{px,nx,py,ny,pz,nz}.<extension>.
struct SkyboxSet {
    std::string name;
    std::string extension;
    SkyModel model;
};

// A sample-scene texture <root>/scenes/textures/<name>.png, aspect:1 wide.
struct TextureSet {
    std::string name;
    int aspect;
    TextureModel model;
};

const std::vector<SkyboxSet> &skyboxSets();
const std::vector<TextureSet> &textureSets();

std::string faceFilePath(const SkyboxSet &set, const std::string &root, int face);
std::string textureFilePath(const TextureSet &texture, const std::string &root);

// Render and write all six faces, `size` texels a side (folders are created).
// Returns the files written. Throws rt::ImageError.
std::vector<std::string> writeSkyboxSet(const SkyboxSet &set, const std::string &root, int size);

// Render and write the texture `width` texels wide. Returns the file written.
std::string writeTexture(const TextureSet &texture, const std::string &root, int width);

} // namespace rt::skygen
