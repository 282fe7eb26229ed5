// libFuzzer target: arbitrary bytes as a scene file (rt::parseScene). Relative texture
// and skybox names resolve against tests/data/scene_loader, whose image and tiny skybox
// the seed scenes name, so the fuzzer also reaches the image paths behind them.
#include "FuzzInputs.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    // run.sh gives a folder of a fixed path (paths reach messages, and their lengths the
    // coverage counts: the same path on every machine keeps a seed's run the same).
    static const std::string baseDir = [] {
        const char *fixed = std::getenv("RT_FUZZ_SCENE_BASE_DIR");
        return std::string(fixed && *fixed ? fixed : RT_FUZZ_SCENE_BASE_DIR);
    }();
    rt::fuzz::loadSceneBytes(data, size, baseDir);
    return 0;
}
