// Array capacities of glsl.frag's uniform blocks. ShaderFeatures writes them as the
// shader's *_CAPACITY defines; SceneBuffers pads each block to them. Objects past them
// are found through the bounding hierarchy (its buffers have no such limit).
#pragma once

#include "scene/Scene.h"

namespace rt {

// Array capacities of glsl.frag's uniform blocks (its *_CAPACITY defines, set from
// here by ShaderFeatures::defines): the loader's limits for materials, lights and
// textures; for objects, the most the brute-force loops take (a block holds 64 KiB).
namespace gpuCapacity {
constexpr int materials = limits::maxMaterials;
constexpr int spheres = 256;
constexpr int planes = 256;
constexpr int boxes = 64;
constexpr int lights = limits::maxLights;
constexpr int textures = limits::maxTextures;
} // namespace gpuCapacity

} // namespace rt
