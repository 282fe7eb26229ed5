// libFuzzer target: arbitrary bytes as an image file and as a cube map's six faces
// (rt::readImage and rt::loadCubeMap, through OpenImageIO), under the loader's size limit.
#include "FuzzInputs.h"

#include <QCoreApplication>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    // One scratch folder per process, fuzzing jobs may run side by side; run.sh gives one
    // of a fixed path (not named by the process id), so that a seed's run is the same on
    // every machine.
    static const std::string scratch = [] {
        const char *fixed = std::getenv("RT_FUZZ_SCRATCH_DIR");
        return fixed && *fixed ? std::string(fixed)
                               : (std::filesystem::temp_directory_path()
                                   / ("rt-fuzz-image-" + std::to_string(QCoreApplication::applicationPid())))
                                     .string();
    }();
    rt::fuzz::loadImageBytes(data, size, scratch);
    return 0;
}
