// shader_variants OUT_DIR [GLSL_VERSION...]: writes the full source of each program of
// the covering set (ShaderVariants.h) through the renderer's own assembly
// (rt::tracerProgramSource), one folder per GLSL version: OUT_DIR/glsl<N>/fullscreen.vert
// and OUT_DIR/glsl<N>/<label>.frag. Without versions, every version the shaders are
// written for (rt::glslVersions). CI validates them with glslangValidator
// (tests/validate_shader_variants.sh).
#include "ShaderVariants.h"

#include "shader/ShaderSource.h"

#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

void writeText(const fs::path &path, const std::string &text)
{
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out)
        throw std::runtime_error("cannot write " + path.string());
}

} // namespace

int main(int argc, char **argv)
{
    if (argc < 2) {
        std::cerr << "usage: shader_variants OUT_DIR [GLSL_VERSION...]" << std::endl;
        return 2;
    }
    std::vector<int> versions;
    for (int i = 2; i < argc; ++i) {
        try {
            versions.push_back(std::stoi(argv[i]));
        } catch (const std::exception &) {
            std::cerr << "shader_variants: not a GLSL version: " << argv[i] << std::endl;
            return 2;
        }
    }
    if (versions.empty())
        versions = rt::glslVersions();
    try {
        const std::vector<rt::variants::ShaderVariant> variants = rt::variants::coveringVariants();
        std::vector<rt::ShaderFeatures> sets;
        for (const rt::variants::ShaderVariant &variant : variants)
            sets.push_back(variant.features);
        const std::size_t allowed = rt::variants::allowedPairs().size();
        const std::size_t covered = rt::variants::coveredPairs(sets).size();
        if (covered != allowed)
            throw std::runtime_error(
                "the set covers " + std::to_string(covered) + " of the " + std::to_string(allowed) + " allowed pairs");
        for (const int version : versions) {
            const fs::path folder = fs::path(argv[1]) / ("glsl" + std::to_string(version));
            fs::create_directories(folder);
            bool vertexWritten = false;
            for (const rt::variants::ShaderVariant &variant : variants) {
                const rt::TracerProgramSource source
                    = rt::tracerProgramSource(rt::tracerProgramDefines(variant.features, variant.view), version);
                if (!vertexWritten)
                    writeText(folder / "fullscreen.vert", source.vertex);
                vertexWritten = true;
                writeText(folder / (variant.label + ".frag"), source.fragment);
            }
            std::cout << "shader_variants: " << variants.size() << " programs for GLSL " << version << " in "
                      << folder.string() << " (pairs of " << rt::variants::switchNames().size() << " switches: all "
                      << allowed << " the table allows covered)" << std::endl;
        }
    } catch (const std::exception &e) {
        std::cerr << "shader_variants: " << e.what() << std::endl;
        return 1;
    }
    return 0;
}
