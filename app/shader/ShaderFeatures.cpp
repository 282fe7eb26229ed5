#include "shader/ShaderFeatures.h"

#include "scene/TracedTriangles.h"
#include "shader/ShaderCapacities.h"

#include <algorithm>
#include <iterator>

namespace rt {

namespace {

bool anyMaterial(const Scene &scene, bool (*test)(const Material &))
{
    return std::any_of(scene.materials.begin(), scene.materials.end(), test);
}

// Whether some object of the list has a textured material.
template<typename Objects> bool anyTextured(const Scene &scene, const Objects &objects)
{
    return std::any_of(objects.begin(), objects.end(), [&scene](const auto &object) {
        const auto index = static_cast<std::size_t>(object.material);
        return index < scene.materials.size() && scene.materials[index].texture >= 0;
    });
}

// Whether some triangle the GPU traces (docs/tracing-conventions.md, "Triangles") has a
// textured material: a mesh's or a box's with a transform.
bool anyTexturedTriangle(const Scene &scene)
{
    const auto textured = [&scene](int material) {
        const auto index = static_cast<std::size_t>(material);
        return index < scene.materials.size() && scene.materials[index].texture >= 0;
    };
    return std::any_of(scene.meshes.begin(), scene.meshes.end(),
               [&](const Mesh &mesh) { return mesh.triangleCount > 0 && textured(mesh.material); })
        || std::any_of(scene.boxes.begin(), scene.boxes.end(),
            [&](const Box &box) { return tracedAsTriangles(box) && textured(box.material); });
}

// The axis-aligned boxes: the slab test's (a box with a transform is twelve triangles).
std::vector<Box> axisAlignedBoxes(const Scene &scene)
{
    std::vector<Box> boxes;
    std::copy_if(scene.boxes.begin(), scene.boxes.end(), std::back_inserter(boxes),
        [](const Box &box) { return !tracedAsTriangles(box); });
    return boxes;
}

// More objects of a kind than the crossover (or than the brute-force loops hold).
bool needsHierarchy(std::size_t objects, int loopCapacity)
{
    return objects > static_cast<std::size_t>(std::min(hierarchyCrossoverObjects, loopCapacity));
}

bool phong(const Scene &scene)
{
    return scene.render.shading == Shading::Phong;
}

// How a row's flag depends on the other flags in every program the renderer compiles
// (specialised, baseline, with effects switched off): Needs, on only where `rule` holds
// (shadows need local shading); Follows, on exactly where it holds (a flag that sums up
// others). Free rows depend on the scene alone. No row depends on the Phong mode: the
// baseline compiles shadows and the ray queue into a Phong scene's program too.
struct Dependency {
    enum Kind { Free, Needs, Follows } kind = Free;
    bool (*rule)(const ShaderFeatures &) = nullptr;
};

Dependency needs(bool (*rule)(const ShaderFeatures &))
{
    return {Dependency::Needs, rule};
}

Dependency follows(bool (*rule)(const ShaderFeatures &))
{
    return {Dependency::Follows, rule};
}

// One row per effect: its flag, its --stats name, its #define, and when a scene calls
// for it, given the rows above it (the rows are in the order their rules need).
// `baseline`: compiled into the unspecialised program whatever the scene (false only for
// the Phong mode, which changes the picture rather than adding to it, and the triangles').
// `dependency`: what `calledFor` implies about the other flags (tableAllows; the tests
// hold the two together).
struct FeatureRow {
    bool ShaderFeatures::*flag;
    const char *name;
    const char *define;
    bool (*calledFor)(const Scene &, const ShaderFeatures &soFar);
    bool baseline;
    Dependency dependency = {};
};

const FeatureRow featureTable[] = {
    {&ShaderFeatures::spheres, "spheres", "FEATURE_SPHERES",
        [](const Scene &s, const ShaderFeatures &) { return !s.spheres.empty(); }, true},
    {&ShaderFeatures::planes, "planes", "FEATURE_PLANES",
        [](const Scene &s, const ShaderFeatures &) { return !s.planes.empty(); }, true},
    {&ShaderFeatures::boxes, "boxes", "FEATURE_BOXES",
        [](const Scene &s, const ShaderFeatures &) { return axisAlignedBoxCount(s) > 0; }, true},
    // Not in the baseline: a scene without triangles gets the program it had before they
    // existed, unspecialised too (the shading normal and the triangle walk would cost every
    // pixel and change nothing); a scene with them has them in both.
    {&ShaderFeatures::triangles, "triangles", "FEATURE_TRIANGLES",
        [](const Scene &s, const ShaderFeatures &) { return hasTracedTriangles(s); }, false},
    {&ShaderFeatures::local, "local_shading", "FEATURE_LOCAL",
        [](const Scene &s, const ShaderFeatures &) {
            return anyMaterial(s, [](const Material &m) { return m.phongFactor > 0.0; });
        },
        true},
    {&ShaderFeatures::shadows, "shadows", "FEATURE_SHADOWS",
        [](const Scene &s, const ShaderFeatures &f) { return f.local && !phong(s) && !s.lights.empty(); }, true,
        needs([](const ShaderFeatures &f) { return f.local; })},
    // Any light of radius > 0 is sampled on its disc, one sample too (at the Vogel point
    // k = 0 of m = 1, not at the centre: docs/tracing-conventions.md).
    {&ShaderFeatures::softShadows, "soft_shadows", "FEATURE_SOFT_SHADOWS",
        [](const Scene &s, const ShaderFeatures &f) {
            return f.shadows
                && std::any_of(s.lights.begin(), s.lights.end(), [](const Light &l) { return l.radius > 0.0; });
        },
        true, needs([](const ShaderFeatures &f) { return f.shadows; })},
    {&ShaderFeatures::transport, "reflection", "FEATURE_TRANSPORT",
        [](const Scene &s, const ShaderFeatures &) {
            return !phong(s) && anyMaterial(s, [](const Material &m) { return m.phongFactor < 1.0; });
        },
        true},
    {&ShaderFeatures::refraction, "refraction", "FEATURE_REFRACTION",
        [](const Scene &s, const ShaderFeatures &f) {
            return f.transport && anyMaterial(s, [](const Material &m) { return m.phongFactor < 1.0 && m.eta > 0.0; });
        },
        true, needs([](const ShaderFeatures &f) { return f.transport; })},
    // Texture coordinates are compiled in only for the kinds of object that carry a
    // texture: every line of the shader runs for every pixel on llvmpipe (glsl.frag), and
    // a sphere's (atan, asin) is long.
    {&ShaderFeatures::sphereTextures, "sphere_textures", "FEATURE_SPHERE_TEXTURES",
        [](const Scene &s, const ShaderFeatures &) { return anyTextured(s, s.spheres); }, true,
        needs([](const ShaderFeatures &f) { return f.spheres; })},
    {&ShaderFeatures::planeTextures, "plane_textures", "FEATURE_PLANE_TEXTURES",
        [](const Scene &s, const ShaderFeatures &) { return anyTextured(s, s.planes); }, true,
        needs([](const ShaderFeatures &f) { return f.planes; })},
    {&ShaderFeatures::boxTextures, "box_textures", "FEATURE_BOX_TEXTURES",
        [](const Scene &s, const ShaderFeatures &) { return anyTextured(s, axisAlignedBoxes(s)); }, true,
        needs([](const ShaderFeatures &f) { return f.boxes; })},
    {&ShaderFeatures::triangleTextures, "triangle_textures", "FEATURE_TRIANGLE_TEXTURES",
        [](const Scene &s, const ShaderFeatures &f) { return f.triangles && anyTexturedTriangle(s); }, false,
        needs([](const ShaderFeatures &f) { return f.triangles; })},
    {&ShaderFeatures::textures, "textures", "FEATURE_TEXTURES",
        [](const Scene &, const ShaderFeatures &f) {
            return f.sphereTextures || f.planeTextures || f.boxTextures || f.triangleTextures;
        },
        true, follows([](const ShaderFeatures &f) {
            return f.sphereTextures || f.planeTextures || f.boxTextures || f.triangleTextures;
        })},
    {&ShaderFeatures::skybox, "skybox", "FEATURE_SKYBOX",
        [](const Scene &s, const ShaderFeatures &) { return s.skybox.has_value(); }, true},
    {&ShaderFeatures::supersampling, "supersampling", "FEATURE_SUPERSAMPLING",
        [](const Scene &s, const ShaderFeatures &) { return s.render.samplesPerPixel > 1; }, true},
    {&ShaderFeatures::sphereHierarchy, "sphere_hierarchy", "HIERARCHY_SPHERES",
        [](const Scene &s, const ShaderFeatures &) { return needsHierarchy(s.spheres.size(), gpuCapacity::spheres); },
        true, needs([](const ShaderFeatures &f) { return f.spheres; })},
    {&ShaderFeatures::planeHierarchy, "plane_hierarchy", "HIERARCHY_PLANES",
        [](const Scene &s, const ShaderFeatures &) { return needsHierarchy(s.planes.size(), gpuCapacity::planes); },
        true, needs([](const ShaderFeatures &f) { return f.planes; })},
    {&ShaderFeatures::boxHierarchy, "box_hierarchy", "HIERARCHY_BOXES",
        [](const Scene &s, const ShaderFeatures &) {
            return needsHierarchy(static_cast<std::size_t>(axisAlignedBoxCount(s)), gpuCapacity::boxes);
        },
        true, needs([](const ShaderFeatures &f) { return f.boxes; })},
    // Triangles have no brute-force loop: always found through the hierarchy.
    {&ShaderFeatures::triangleHierarchy, "triangle_hierarchy", "HIERARCHY_TRIANGLES",
        [](const Scene &, const ShaderFeatures &f) { return f.triangles; }, false,
        follows([](const ShaderFeatures &f) { return f.triangles; })},
    {&ShaderFeatures::hierarchy, "hierarchy", "FEATURE_HIERARCHY",
        [](const Scene &, const ShaderFeatures &f) {
            return f.sphereHierarchy || f.planeHierarchy || f.boxHierarchy || f.triangleHierarchy;
        },
        true, follows([](const ShaderFeatures &f) {
            return f.sphereHierarchy || f.planeHierarchy || f.boxHierarchy || f.triangleHierarchy;
        })},
    {&ShaderFeatures::phongShading, "phong_only", "SHADING_PHONG",
        [](const Scene &s, const ShaderFeatures &) { return phong(s); }, false},
};

} // namespace

bool ShaderFeatures::operator==(const ShaderFeatures &other) const
{
    return queueSize == other.queueSize
        && std::all_of(std::begin(featureTable), std::end(featureTable),
            [&](const FeatureRow &row) { return this->*row.flag == other.*row.flag; });
}

std::vector<FeatureSwitch> featureSwitches()
{
    std::vector<FeatureSwitch> switches;
    for (const FeatureRow &row : featureTable)
        switches.push_back({row.name, row.flag});
    return switches;
}

bool tableAllows(const ShaderFeatures &features)
{
    return std::all_of(std::begin(featureTable), std::end(featureTable), [&](const FeatureRow &row) {
        const bool on = features.*row.flag;
        switch (row.dependency.kind) {
        case Dependency::Needs:
            return !on || row.dependency.rule(features);
        case Dependency::Follows:
            return on == row.dependency.rule(features);
        case Dependency::Free:
            break;
        }
        return true;
    });
}

std::vector<std::string> ShaderFeatures::names() const
{
    std::vector<std::string> result;
    for (const FeatureRow &row : featureTable) {
        if (this->*row.flag)
            result.emplace_back(row.name);
    }
    return result;
}

std::string ShaderFeatures::defines() const
{
    std::string text;
    for (const FeatureRow &row : featureTable) {
        if (this->*row.flag)
            text += std::string("#define ") + row.define + "\n";
    }
    text += "#define QMAX " + std::to_string(std::max(queueSize, 1)) + "\n";
    const std::pair<int, const char *> counts[] = {{sphereCount, "SPHERE_COUNT"}, {planeCount, "PLANE_COUNT"},
        {boxCount, "BOX_COUNT"}, {lightCount, "LIGHT_COUNT"}};
    for (const auto &[count, name] : counts) {
        if (count >= 0)
            text += std::string("#define ") + name + " " + std::to_string(count) + "\n";
    }
    const std::pair<int, const char *> capacities[]
        = {{gpuCapacity::materials, "MATERIAL_CAPACITY"}, {gpuCapacity::spheres, "SPHERE_CAPACITY"},
            {gpuCapacity::planes, "PLANE_CAPACITY"}, {gpuCapacity::boxes, "BOX_CAPACITY"},
            {gpuCapacity::lights, "LIGHT_CAPACITY"}, {gpuCapacity::textures, "TEXTURE_CAPACITY"}};
    for (const auto &[capacity, name] : capacities)
        text += std::string("#define ") + name + " " + std::to_string(capacity) + "\n";
    return text;
}

ShaderFeatures featuresFor(const Scene &scene)
{
    ShaderFeatures f;
    for (const FeatureRow &row : featureTable)
        f.*row.flag = row.calledFor(scene, f);
    // Without refraction every hit spawns at most one ray, which is taken before the
    // next is spawned: one entry is all the queue can ever hold. With refraction, as many
    // as a view fills (firstFrameQueueEntries): the first frame then needs one program,
    // and the renderer compiles the entries that frame filled for the frames after it.
    f.queueSize = f.refraction ? std::min(scene.render.queueSize, firstFrameQueueEntries) : 1;
    // A kind in the hierarchy has no count compiled in: one program serves every size.
    f.sphereCount = f.sphereHierarchy ? -1 : static_cast<int>(scene.spheres.size());
    f.planeCount = f.planeHierarchy ? -1 : static_cast<int>(scene.planes.size());
    f.boxCount = f.boxHierarchy ? -1 : axisAlignedBoxCount(scene);
    f.lightCount = static_cast<int>(scene.lights.size());
    return f;
}

ShaderFeatures allFeatures(const Scene &scene)
{
    ShaderFeatures f;
    for (const FeatureRow &row : featureTable)
        f.*row.flag = row.baseline || row.calledFor(scene, f);
    f.queueSize = scene.render.queueSize;
    return f;
}

} // namespace rt
