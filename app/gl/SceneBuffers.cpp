#include "gl/SceneBuffers.h"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace rt {

namespace {

glm::vec4 relative(const glm::dvec3 &p, const glm::dvec3 &origin, float w)
{
    return glm::vec4(glm::vec3(p - origin), w); // subtract in double, then round once
}

GpuPlane packPlane(const Plane &plane, const glm::dvec3 &origin)
{
    const glm::dvec3 normal = glm::normalize(glm::cross(plane.width, plane.height));
    return {relative(plane.point, origin, static_cast<float>(plane.material)), glm::vec4(glm::vec3(plane.width), 0.0f),
        glm::vec4(glm::vec3(plane.height), 0.0f), glm::vec4(glm::vec3(normal), 0.0f)};
}

void appendTexels(std::vector<glm::vec4> &texels, const Image &image)
{
    for (std::size_t i = 0; i < image.pixels.size(); i += 3)
        texels.emplace_back(image.pixels[i], image.pixels[i + 1], image.pixels[i + 2], 1.0f);
}

} // namespace

PackedScene packScene(const Scene &scene, const glm::dvec3 &origin)
{
    PackedScene packed;
    for (const Material &m : scene.materials) {
        packed.materials.push_back({glm::vec4(glm::vec3(m.ambient), static_cast<float>(m.phongFactor)),
            glm::vec4(glm::vec3(m.diffuse), static_cast<float>(m.eta)),
            glm::vec4(glm::vec3(m.specular), static_cast<float>(m.shininess)), glm::ivec4(m.texture, 0, 0, 0)});
    }
    for (const Sphere &s : scene.spheres)
        packed.spheres.push_back(packSphere(s, origin));
    for (const Plane &p : scene.planes)
        packed.planes.push_back(packPlane(p, origin));
    for (const Box &box : scene.boxes)
        packed.boxes.push_back(
            {relative(box.min, origin, static_cast<float>(box.material)), relative(box.max, origin, 0.0f)});
    for (const Light &l : scene.lights) {
        packed.lights.push_back({relative(l.position, origin, static_cast<float>(l.radius)),
            glm::vec4(glm::vec3(l.color), static_cast<float>(l.samples))});
    }
    return packed;
}

GpuSphere packSphere(const Sphere &sphere, const glm::dvec3 &origin)
{
    return {relative(sphere.center, origin, static_cast<float>(sphere.radius)), glm::ivec4(sphere.material, 0, 0, 0)};
}

std::size_t packedTexelCount(const Scene &scene)
{
    std::size_t count = 0;
    for (const Image &texture : scene.textures)
        count += texture.pixels.size() / 3;
    if (scene.skybox) {
        for (const Image &face : scene.skybox->faces)
            count += face.pixels.size() / 3;
    }
    return count;
}

PackedTextures packTextures(const Scene &scene)
{
    PackedTextures packed;
    for (const Image &texture : scene.textures) {
        packed.textures.push_back(
            {glm::ivec4(static_cast<int>(packed.texels.size()), texture.width, texture.height, 0)});
        appendTexels(packed.texels, texture);
    }
    if (scene.skybox) {
        packed.skyFaces = glm::ivec2(static_cast<int>(packed.texels.size()), scene.skybox->size());
        for (const Image &face : scene.skybox->faces)
            appendTexels(packed.texels, face);
    }
    return packed;
}

CameraFrame cameraFrame(const Camera &camera, double aspect)
{
    // The contract: F = normalize(target - position), R = normalize(F x up), U = R x F.
    const glm::dvec3 forward = glm::normalize(camera.target - camera.position);
    const glm::dvec3 right = glm::normalize(glm::cross(forward, camera.up));
    const glm::dvec3 up = glm::cross(right, forward);
    const double tanHalf = std::tan(glm::radians(camera.fovYDegrees) / 2.0);
    return {glm::vec3(right * (aspect * tanHalf)), glm::vec3(up * tanHalf), glm::vec3(forward)};
}

} // namespace rt
