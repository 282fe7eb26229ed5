// What a scene calls for, as the shader effects to compile in (one #define each).
//
// Derived from the validated scene only, so the GLSL tracer compiles exactly the
// effects the picture needs; `allFeatures` is the unspecialised baseline that must give
// the same image (--no-specialize).
#pragma once

#include "scene/Scene.h"

#include <string>
#include <vector>

namespace rt {

// The queue entries a specialised shader with refraction traces a scene's first frame
// with (at most the scene's queue_size): the sample scenes' views fill 4 to 16, so one
// compilation gives the first picture (docs/shader-features.md). Compiling all 64 a
// scene may ask for costs 1.4x as long as 16 on llvmpipe; a view that fills more grows.
constexpr int firstFrameQueueEntries = 16;

// The fewest queue entries the renderer compiles for a scene with refraction once its
// first frame has shown how many the view fills (see ShaderFeatures::queueSize): the
// sample scenes' views fill 4 to 16 (docs/shader-features.md), and each entry fewer would
// save little against a recompile when the camera turns to a view that wants more.
constexpr int minimumQueueEntries = 4;

// Objects of a kind from which the bounding hierarchy finds them faster than the
// brute-force loops on llvmpipe (measured: docs/performance.md, "The bounding
// hierarchy"); a kind with more objects than the loops' uniform blocks hold always goes
// through it.
constexpr int hierarchyCrossoverObjects = 48;

struct ShaderFeatures {
    bool spheres = false;
    bool planes = false; // free planes
    bool boxes = false; // axis-aligned boxes (the slab test)
    bool triangles = false; // meshes' triangles or boxes with a transform (always in the hierarchy)
    bool local = false; // some material has phong_factor > 0
    bool shadows = false; // local shading with lights and ray-traced shading
    bool softShadows = false; // some light with radius > 0 (sampled on its disc, even once)
    bool transport = false; // some material has phong_factor < 1: the ray queue
    bool refraction = false; // ... with eta > 0
    bool textures = false; // some object's material has a texture; by kind of object:
    bool sphereTextures = false, planeTextures = false, boxTextures = false, triangleTextures = false;
    bool skybox = false;
    bool supersampling = false; // samples_per_pixel > 1
    bool phongShading = false; // render.shading "phong"
    // Objects found through the bounding hierarchy instead of testing every one: by kind,
    // for the kinds with more objects than hierarchyCrossoverObjects (the rest keep the
    // brute-force loops); `hierarchy` when any kind is in it.
    bool hierarchy = false;
    bool sphereHierarchy = false, planeHierarchy = false, boxHierarchy = false, triangleHierarchy = false;
    // QMAX, the queue entries compiled in. The scene's queue_size is the contract's
    // capacity; featuresFor compiles at most firstFrameQueueEntries of them first; after
    // the first frame the renderer compiles the entries that frame filled (at least
    // minimumQueueEntries) and doubles them while some later pixel wants more (the queue's
    // cost grows with its entries, and most views fill far fewer than queue_size).
    int queueSize = 1;
    // Object counts compiled in as constants (loops unroll, scene reads become scalar);
    // -1: read from a uniform at run time (the full shader), or not used (the hierarchy).
    int sphereCount = -1, planeCount = -1, boxCount = -1, lightCount = -1;

    bool operator==(const ShaderFeatures &other) const;
    bool operator!=(const ShaderFeatures &other) const { return !(*this == other); }

    // The effects compiled in, by their --stats names ("spheres", "soft_shadows", ...).
    std::vector<std::string> names() const;
    // The preprocessor lines that go after #version.
    std::string defines() const;
};

// One effect of the table: its --stats name and its flag, for a caller that enumerates the
// programs the renderer can compile (tools/shader_variants).
struct FeatureSwitch {
    std::string name;
    bool ShaderFeatures::*flag;
};

// The table's effects, in its order.
std::vector<FeatureSwitch> featureSwitches();

// Whether the flags are a set the table's rules can give: each flag's dependency on the
// others holds (shadows need local shading, soft shadows shadows, refraction the ray
// queue, a kind's textures and hierarchy objects of that kind; `textures` and
// `hierarchy` are on exactly when one of their kinds is, the triangles' hierarchy exactly
// with the triangles). featuresFor's and allFeatures' results are, with effects switched
// off (withEffects) too.
bool tableAllows(const ShaderFeatures &features);

// Exactly the effects the scene calls for.
ShaderFeatures featuresFor(const Scene &scene);

// Every effect compiled in: the baseline. Its image equals the specialised one.
ShaderFeatures allFeatures(const Scene &scene);

} // namespace rt
