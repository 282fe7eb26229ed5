// Array capacities of glsl.frag's uniform blocks: the loader's limits. ShaderFeatures
// writes them as the shader's *_CAPACITY defines; SceneBuffers pads each block to them.
#pragma once

#include "scene/Scene.h"

namespace rt {

// Array capacities of glsl.frag's uniform blocks (its *_CAPACITY defines, set from
// here by ShaderFeatures::defines): the loader's limits.
namespace gpuCapacity {
constexpr int materials = limits::maxMaterials;
constexpr int spheres = limits::maxSpheres;
constexpr int planes = limits::maxPlanes;
constexpr int boxes = limits::maxBoxes;
constexpr int lights = limits::maxLights;
constexpr int textures = limits::maxTextures;
} // namespace gpuCapacity

} // namespace rt
