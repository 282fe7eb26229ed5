// One fuzz input through the project's loaders: the code the libFuzzer targets
// (fuzz_scene_loader, fuzz_image_loading, fuzz_obj_file) and the replay of their findings
// (test_fuzz_regressions) run, so a regression file exercises exactly what found it.
//
// A loader may accept an input or refuse it with its own error (SceneError, ImageError):
// both are fine. Anything else escaping, or a crash, a leak of a limit into a huge
// allocation, undefined behaviour, is a finding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace rt::fuzz {

// The bytes as a scene file in baseDir (where its relative texture and skybox names are
// looked up): rt::parseScene.
void loadSceneBytes(const std::uint8_t *data, std::size_t size, const std::string &baseDir);

// The bytes as image files in scratchDir (a folder of the caller's, emptied as needed),
// named with the extension of the format their magic number names: read as one image
// (rt::readImage) and, where that succeeds, as all six faces of a cube map
// (rt::loadCubeMap), both with a side limit of 64 (the scene loader's is 4096: the same
// code, with smaller allocations).
void loadImageBytes(const std::uint8_t *data, std::size_t size, const std::string &scratchDir);

// The bytes as the OBJ file of a scene's two meshes, one as it is and one mirrored, sheared
// and moved (rt::parseScene, which reads it through app/scene/ObjFile): written to mesh.obj
// in scratchDir (a folder of the caller's).
void loadObjBytes(const std::uint8_t *data, std::size_t size, const std::string &scratchDir);

} // namespace rt::fuzz
