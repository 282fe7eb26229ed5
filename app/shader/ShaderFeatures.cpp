#include "shader/ShaderFeatures.h"

#include "shader/ShaderCapacities.h"

#include <algorithm>
#include <tuple>

namespace rt {

namespace {

auto asTuple(const ShaderFeatures &f)
{
    return std::tie(f.spheres, f.planes, f.boxes, f.local, f.shadows, f.softShadows, f.transport, f.refraction,
        f.textures, f.sphereTextures, f.planeTextures, f.boxTextures, f.skybox, f.supersampling, f.phongShading,
        f.queueSize);
}

} // namespace

bool ShaderFeatures::operator==(const ShaderFeatures &other) const
{
    return asTuple(*this) == asTuple(other);
}

std::vector<std::string> ShaderFeatures::names() const
{
    const std::pair<bool, const char *> all[] = {
        {spheres, "spheres"},
        {planes, "planes"},
        {boxes, "boxes"},
        {local, "local_shading"},
        {shadows, "shadows"},
        {softShadows, "soft_shadows"},
        {transport, "reflection"},
        {refraction, "refraction"},
        {textures, "textures"},
        {sphereTextures, "sphere_textures"},
        {planeTextures, "plane_textures"},
        {boxTextures, "box_textures"},
        {skybox, "skybox"},
        {supersampling, "supersampling"},
        {phongShading, "phong_only"},
    };
    std::vector<std::string> result;
    for (const auto &[on, name] : all) {
        if (on)
            result.emplace_back(name);
    }
    return result;
}

std::string ShaderFeatures::defines() const
{
    const std::pair<bool, const char *> all[] = {
        {spheres, "FEATURE_SPHERES"},
        {planes, "FEATURE_PLANES"},
        {boxes, "FEATURE_BOXES"},
        {local, "FEATURE_LOCAL"},
        {shadows, "FEATURE_SHADOWS"},
        {softShadows, "FEATURE_SOFT_SHADOWS"},
        {transport, "FEATURE_TRANSPORT"},
        {refraction, "FEATURE_REFRACTION"},
        {textures, "FEATURE_TEXTURES"},
        {sphereTextures, "FEATURE_SPHERE_TEXTURES"},
        {planeTextures, "FEATURE_PLANE_TEXTURES"},
        {boxTextures, "FEATURE_BOX_TEXTURES"},
        {skybox, "FEATURE_SKYBOX"},
        {supersampling, "FEATURE_SUPERSAMPLING"},
        {phongShading, "SHADING_PHONG"},
    };
    std::string text;
    for (const auto &[on, name] : all) {
        if (on)
            text += std::string("#define ") + name + "\n";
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
    const bool phong = scene.render.shading == Shading::Phong;
    f.phongShading = phong;
    f.spheres = !scene.spheres.empty();
    f.planes = !scene.planes.empty();
    f.boxes = !scene.boxes.empty();
    f.local = std::any_of(
        scene.materials.begin(), scene.materials.end(), [](const Material &m) { return m.phongFactor > 0.0; });
    f.shadows = f.local && !phong && !scene.lights.empty();
    // Any light of radius > 0 is sampled on its disc, one sample too (at the Vogel point
    // k = 0 of m = 1, not at the centre: docs/tracing-conventions.md).
    f.softShadows = f.shadows
        && std::any_of(scene.lights.begin(), scene.lights.end(), [](const Light &l) { return l.radius > 0.0; });
    f.transport = !phong && std::any_of(scene.materials.begin(), scene.materials.end(), [](const Material &m) {
        return m.phongFactor < 1.0;
    });
    f.refraction = f.transport && std::any_of(scene.materials.begin(), scene.materials.end(), [](const Material &m) {
        return m.phongFactor < 1.0 && m.eta > 0.0;
    });
    // Texture coordinates are compiled in only for the kinds of object that carry a
    // texture: every line of the shader runs for every pixel on llvmpipe (glsl.frag), and
    // a sphere's (atan, asin) is long.
    const auto textured = [&scene](const auto &objects) {
        return std::any_of(objects.begin(), objects.end(), [&scene](const auto &object) {
            const auto index = static_cast<std::size_t>(object.material);
            return index < scene.materials.size() && scene.materials[index].texture >= 0;
        });
    };
    f.sphereTextures = textured(scene.spheres);
    f.planeTextures = textured(scene.planes);
    f.boxTextures = textured(scene.boxes);
    f.textures = f.sphereTextures || f.planeTextures || f.boxTextures;
    f.skybox = scene.skybox.has_value();
    f.supersampling = scene.render.samplesPerPixel > 1;
    // Without refraction every hit spawns at most one ray, which is taken before the
    // next is spawned: one entry is all the queue can ever hold. With refraction, start
    // small: the renderer grows the entries when a pixel wants more.
    f.queueSize = f.refraction ? std::min(scene.render.queueSize, initialQueueEntries) : 1;
    f.sphereCount = static_cast<int>(scene.spheres.size());
    f.planeCount = static_cast<int>(scene.planes.size());
    f.boxCount = static_cast<int>(scene.boxes.size());
    f.lightCount = static_cast<int>(scene.lights.size());
    return f;
}

ShaderFeatures allFeatures(const Scene &scene)
{
    ShaderFeatures f;
    f.phongShading = scene.render.shading == Shading::Phong;
    f.spheres = f.planes = f.boxes = true;
    f.local = f.shadows = f.softShadows = true;
    f.transport = f.refraction = true;
    f.textures = f.sphereTextures = f.planeTextures = f.boxTextures = true;
    f.skybox = f.supersampling = true;
    f.queueSize = scene.render.queueSize;
    return f;
}

} // namespace rt
