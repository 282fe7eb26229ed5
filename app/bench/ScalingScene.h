// Generated scenes of many balls, for the scaling sweep (`raytrace --bench --scaling`)
// and the ball-field sample scenes (`raytrace --ball-field N`).
//
// Both start from the showcase's scene file (scenes/default.json): its camera, skybox,
// ambient light, point light, materials, floor and render settings (depth 8, queue 16),
// without its balls and its glass box. They are pure functions of their arguments (a
// fixed seed gives the same file on every machine: the generator draws from
// std::mt19937, whose sequence the C++ standard fixes, through its own mapping to
// [0, 1), not through a library distribution).
//
// A GeneratedScene is scene-file JSON: the loader validates it like any file, so the
// tracer sees exactly what a user's file would give, and refuses it (with its message)
// beyond its limits. Only POV-Ray, which has no such limits, is given the scene past
// them, through sceneBeyondLimits.
#pragma once

#include "scene/Scene.h"

#include <QByteArray>
#include <QJsonArray>
#include <QJsonObject>

#include <cstdint>
#include <string>

namespace rt {

struct GeneratedScene {
    QJsonObject document; // the scene file without its "spheres"
    QJsonArray spheres; // {center, radius, material}, one object per ball

    // The scene file: the document indented, one ball per line.
    QByteArray json() const;
};

constexpr std::uint32_t defaultScalingSeed = 12;

// N balls on a jittered grid over the floor, one per cell of a ceil(sqrt N)-sided grid
// (cells picked at random where N is not a square), each resting on the floor with a
// radius of 0.3 cells (at most 0.5): exactly round(0.7 N) Phong (the showcase's Phong
// materials, picked at random), round(0.15 N) mirror, the rest glass, shuffled.
// Throws std::invalid_argument when showcase lacks a Phong, mirror or glass material or
// a floor, or when sphereCount < 1.
GeneratedScene scalingScene(const QJsonObject &showcase, int sphereCount, std::uint32_t seed = defaultScalingSeed);

// A sample scene: smallBalls small balls of mixed materials (twelve Phong hues, mirror,
// glass) in a jittered grid around three large ones (glass, mirror, brass), seen from
// above the floor's front edge, with extra.title and extra.description.
GeneratedScene ballField(const QJsonObject &showcase, int smallBalls, std::uint32_t seed = defaultScalingSeed);

// The showcase without its objects but its floor (its first plane): camera, skybox,
// ambient light, lights, materials and render settings as they are. What the generated
// scenes here and the mesh benchmark (MeshBench.h) place their objects on.
QJsonObject showcaseFloorDocument(const QJsonObject &showcase);

// Rewrites the materials' relative texture paths, which name files relative to fromDir
// (the showcase's folder), to name the same files relative to toDir, where the scene
// file is written.
void rebaseTexturePaths(GeneratedScene &generated, const std::string &fromDir, const std::string &toDir);

// The validated scene of generated, whatever its number of balls: the document without
// its balls goes through the loader (which checks camera, materials, floor, skybox and
// images), then the balls are added, whose radii are > 0 and materials are the
// document's by construction. For POV-Ray's side of the sweep only: the tracer's side
// loads json() through the loader, limits included. Throws SceneError.
Scene sceneBeyondLimits(const GeneratedScene &generated, const std::string &fileName, const std::string &baseDir);

} // namespace rt
