// libFuzzer target: arbitrary bytes as a scene's OBJ file (app/scene/ObjFile through
// tinyobjloader, compiled here instrumented, and the scene loader's transform, mirroring and
// zero-area rules on its triangles).
#include "FuzzInputs.h"

#include <QCoreApplication>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    // As fuzz_image_loading's: a folder of a fixed path from run.sh, so that a seed's run
    // is the same on every machine.
    static const std::string scratch = [] {
        const char *fixed = std::getenv("RT_FUZZ_OBJ_SCRATCH_DIR");
        return fixed && *fixed ? std::string(fixed)
                               : (std::filesystem::temp_directory_path()
                                   / ("rt-fuzz-obj-" + std::to_string(QCoreApplication::applicationPid())))
                                     .string();
    }();
    rt::fuzz::loadObjBytes(data, size, scratch);
    return 0;
}
