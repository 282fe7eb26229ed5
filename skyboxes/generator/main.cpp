// generate_skyboxes OUTPUT_ROOT [--size N] [--only NAME]
//
// Writes the bundled skyboxes to OUTPUT_ROOT/skyboxes/<name>/ and the sample-scene
// textures to OUTPUT_ROOT/scenes/textures/. Everything is a function of direction (or
// texture coordinate) and seeded noise, so a run reproduces the committed files.
// --size N sets the cube faces' side and the textures' width (default 512).
// --only NAME makes one set: lake, sunset, orientation, checker or planet.
#include "generator/Catalogue.h"

#include "image/ImageFile.h"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

constexpr int exitOk = 0;
constexpr int exitFailure = 1;
constexpr int exitBadArguments = 2; // as the raytrace CLI contract does

int usage(const std::string &problem)
{
    std::fprintf(stderr,
        "generate_skyboxes: %s\n"
        "usage: generate_skyboxes OUTPUT_ROOT [--size N] [--only NAME]\n"
        "  NAME: lake, sunset, orientation, checker, planet\n",
        problem.c_str());
    return exitBadArguments;
}

bool isKnownName(const std::string &name)
{
    for (const auto &set : rt::skygen::skyboxSets()) {
        if (set.name == name)
            return true;
    }
    for (const auto &texture : rt::skygen::textureSets()) {
        if (texture.name == name)
            return true;
    }
    return false;
}

} // namespace

int main(int argc, char **argv)
{
    std::string root;
    std::string only;
    int size = 512;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--size" && i + 1 < argc) {
            char *end = nullptr;
            const long value = std::strtol(argv[++i], &end, 10);
            // Even, so the planet's 2:1 texture keeps whole rows; at most 4096, a 200 MB float image.
            if (!end || *end != '\0' || value < 2 || value > 4096 || value % 2 != 0)
                return usage(std::string("--size wants an even number from 2 to 4096, not ") + argv[i]);
            size = static_cast<int>(value);
        } else if (arg == "--only" && i + 1 < argc) {
            only = argv[++i];
            if (!isKnownName(only))
                return usage("no set named " + only);
        } else if (!arg.empty() && arg[0] == '-') {
            return usage("unknown or incomplete option " + arg);
        } else if (root.empty()) {
            root = arg;
        } else {
            return usage("more than one OUTPUT_ROOT given");
        }
    }
    if (root.empty())
        return usage("no OUTPUT_ROOT given");

    try {
        for (const auto &set : rt::skygen::skyboxSets()) {
            if (only.empty() || only == set.name) {
                for (const std::string &file : rt::skygen::writeSkyboxSet(set, root, size))
                    std::printf("wrote %s\n", file.c_str());
            }
        }
        for (const auto &texture : rt::skygen::textureSets()) {
            if (only.empty() || only == texture.name)
                std::printf("wrote %s\n", rt::skygen::writeTexture(texture, root, size).c_str());
        }
    } catch (const rt::ImageError &e) {
        std::fprintf(stderr, "generate_skyboxes: %s\n", e.what());
        return exitFailure;
    }
    return exitOk;
}
