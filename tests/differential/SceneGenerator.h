// Random valid scenes over the whole scene format (docs/scene-format.md), as JSON text
// for the project's own loader: every key and combination the format allows, tiny and
// huge numbers, cameras inside objects. Deterministic: a seed gives the same scene on
// every machine (the generator draws from its own SplitMix64, not <random>'s
// implementation-defined distributions).
#pragma once

#include <QJsonObject>
#include <QString>

#include <cstdint>

namespace rt::differential {

struct GeneratorOptions {
    // Seeds n and n + 1 share their scene's structure (what the shader compiles in:
    // object and light counts, kinds of material, skybox, shading, queue, supersampling)
    // when n / scenesPerStructure is the same, and differ in every value. llvmpipe pays
    // 1 to 2 s for the first draw of each program, so a fixed set of many scenes runs
    // quickly with several per structure; a long hunt gives every scene its own (1).
    int scenesPerStructure = 1;
    // Folder the scene's relative names are resolved from: it holds the textures and the
    // folder skybox the generator names (tests/data/differential).
    QString assetsPrefix = QStringLiteral("assets/");
};

// The scene of `seed`, as the JSON object a scene file holds.
QJsonObject generateScene(std::uint64_t seed, const GeneratorOptions &options = {});

} // namespace rt::differential
