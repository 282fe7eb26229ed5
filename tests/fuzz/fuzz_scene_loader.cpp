// libFuzzer target: arbitrary bytes as a scene file (rt::parseScene). Relative texture
// and skybox names resolve against tests/data/scene_loader, whose image and tiny skybox
// the seed scenes name, so the fuzzer also reaches the image paths behind them.
#include "FuzzInputs.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    rt::fuzz::loadSceneBytes(data, size, RT_FUZZ_SCENE_BASE_DIR);
    return 0;
}
