// libFuzzer target: arbitrary bytes as an image file and as a cube map's six faces
// (rt::readImage and rt::loadCubeMap, through OpenImageIO), under the loader's size limit.
#include "FuzzInputs.h"

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    // One scratch folder per process: fuzzing jobs may run side by side.
    static const std::string scratch
        = (std::filesystem::temp_directory_path() / ("rt-fuzz-image-" + std::to_string(getpid()))).string();
    rt::fuzz::loadImageBytes(data, size, scratch);
    return 0;
}
