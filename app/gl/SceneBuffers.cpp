#include "gl/SceneBuffers.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <exception>
#include <thread>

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

// An axis-aligned box with its number in the scene.
GpuBox packBox(const Box &box, int index, const glm::dvec3 &origin)
{
    return {relative(box.min, origin, static_cast<float>(box.material)),
        relative(box.max, origin, static_cast<float>(index))}; // exact below 2^24
}

GpuTriangleShading packTriangleShading(const TracedTriangle &triangle)
{
    GpuTriangleShading shading {};
    for (std::size_t k = 0; k < 3; ++k)
        shading.normalU[k] = glm::vec4(glm::vec3(triangle.normals[k]), static_cast<float>(triangle.uvs[k].x));
    shading.v = glm::vec4(static_cast<float>(triangle.uvs[0].y), static_cast<float>(triangle.uvs[1].y),
        static_cast<float>(triangle.uvs[2].y), 0.0f);
    return shading;
}

// x as a float no greater (down) or no less (up) than x - pad or x + pad.
float roundedOutward(double x, double pad, bool up)
{
    const double widened = up ? x + pad : x - pad;
    float f = static_cast<float>(widened);
    if (up ? static_cast<double>(f) < widened : static_cast<double>(f) > widened)
        f = std::nextafter(f, up ? INFINITY : -INFINITY);
    return f;
}

// A node's corners relative to origin, each widened by 2^-20 of the largest coordinate
// magnitude in the node: every float coordinate and radius of the objects inside is at
// most that large, so their rounding (2^-24 of it) and the slab test's stay inside.
GpuNode packNode(const HierarchyNode &node, const glm::dvec3 &origin)
{
    const glm::dvec3 lo = node.bounds.lo - origin, hi = node.bounds.hi - origin;
    const glm::dvec3 magnitude = glm::max(glm::abs(lo), glm::abs(hi));
    const double pad = std::ldexp(std::max(magnitude.x, std::max(magnitude.y, magnitude.z)), -20);
    const int leaf = node.first << 6 | node.count << 2 | node.kind;
    return {
        glm::vec3(roundedOutward(lo.x, pad, false), roundedOutward(lo.y, pad, false), roundedOutward(lo.z, pad, false)),
        node.skip,
        glm::vec3(roundedOutward(hi.x, pad, true), roundedOutward(hi.y, pad, true), roundedOutward(hi.z, pad, true)),
        leaf};
}

} // namespace

GpuTriangle packTriangle(const TracedTriangle &triangle, const glm::dvec3 &origin, int shading)
{
    glm::vec3 a(triangle.vertices[0] - origin), b(triangle.vertices[1] - origin), c(triangle.vertices[2] - origin);
    // The float vertices' cross product in double (exact enough to tell zero from not).
    const glm::dvec3 area = glm::cross(glm::dvec3(b) - glm::dvec3(a), glm::dvec3(c) - glm::dvec3(a));
    if (area == glm::dvec3(0.0))
        b = c = a;
    return {a, triangle.object, b, triangle.material, c, shading};
}

glm::dvec3 sphereAnchor(const glm::dvec3 &centerFromCamera, double radius)
{
    const double distance = glm::length(centerFromCamera);
    // A camera at the centre sees every point of the surface as near: any one will do.
    const glm::dvec3 towardCamera = distance > 0.0 ? -centerFromCamera / distance : glm::dvec3(0.0, 1.0, 0.0);
    return centerFromCamera + radius * towardCamera;
}

GpuSphere packSphere(const Sphere &sphere, const glm::dvec3 &origin)
{
    const glm::vec3 anchor(sphereAnchor(sphere.center - origin, sphere.radius));
    return {relative(sphere.center, origin, static_cast<float>(sphere.radius)), glm::vec4(anchor, 0.0f),
        glm::ivec4(sphere.material, 0, 0, 0)};
}

PackedHierarchy packHierarchy(const Scene &scene, const SceneHierarchy &hierarchy, const glm::dvec3 &origin)
{
    PackedHierarchy packed;
    // The triangles (a mesh's million) on a second thread, the rest on this one: each
    // writes arrays of its own.
    std::exception_ptr failure;
    std::thread triangles([&]() noexcept {
        try {
            // The shading records in the same leaf order: triangle i's is record i.
            const std::size_t count = hierarchy.triangleOrder.size();
            packed.triangles.resize(count);
            packed.triangleShading.resize(count);
            for (std::size_t i = 0; i < count; ++i) {
                const TracedTriangle triangle
                    = hierarchy.triangles[static_cast<std::size_t>(hierarchy.triangleOrder[i])];
                packed.triangles[i] = packTriangle(triangle, origin, static_cast<int>(i));
                packed.triangleShading[i] = packTriangleShading(triangle);
            }
        } catch (...) {
            failure = std::current_exception(); // out of memory: thrown again on this thread
        }
    });
    packed.nodes.reserve(hierarchy.nodes.size());
    for (const HierarchyNode &node : hierarchy.nodes)
        packed.nodes.push_back(packNode(node, origin));
    // In leaf order, each with its number in the scene (the object-id view's).
    for (int index : hierarchy.sphereOrder) {
        packed.spheres.push_back(packSphere(scene.spheres[static_cast<std::size_t>(index)], origin));
        packed.spheres.back().materialIndex.y = index;
    }
    for (int index : hierarchy.planeOrder) {
        packed.planes.push_back(packPlane(scene.planes[static_cast<std::size_t>(index)], origin));
        packed.planes.back().width.w = static_cast<float>(index); // exact below 2^24
    }
    for (int index : hierarchy.boxOrder)
        packed.boxes.push_back(packBox(scene.boxes[static_cast<std::size_t>(index)], index, origin));
    triangles.join();
    if (failure)
        std::rethrow_exception(failure);
    return packed;
}

PackedScene packScene(const Scene &scene, const glm::dvec3 &origin, ObjectKinds objects)
{
    PackedScene packed;
    for (const Material &m : scene.materials) {
        packed.materials.push_back({glm::vec4(glm::vec3(m.ambient), static_cast<float>(m.phongFactor)),
            glm::vec4(glm::vec3(m.diffuse), static_cast<float>(m.eta)),
            glm::vec4(glm::vec3(m.specular), static_cast<float>(m.shininess)), glm::ivec4(m.texture, 0, 0, 0)});
    }
    for (std::size_t i = 0; objects.spheres && i < scene.spheres.size(); ++i)
        packed.spheres.push_back(packSphere(scene.spheres[i], origin));
    for (std::size_t i = 0; objects.planes && i < scene.planes.size(); ++i)
        packed.planes.push_back(packPlane(scene.planes[i], origin));
    for (std::size_t i = 0; objects.boxes && i < scene.boxes.size(); ++i) {
        if (!tracedAsTriangles(scene.boxes[i]))
            packed.boxes.push_back(packBox(scene.boxes[i], static_cast<int>(i), origin));
    }
    for (const Light &l : scene.lights) {
        packed.lights.push_back({relative(l.position, origin, static_cast<float>(l.radius)),
            glm::vec4(glm::vec3(l.color), static_cast<float>(l.samples))});
    }
    return packed;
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
