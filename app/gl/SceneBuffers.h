// The scene as the GPU reads it: std140 uniform blocks in camera-relative single precision.
//
// Pure C++ (no GL) so the packing is testable. Positions are shifted by the camera
// position in double precision before they become floats: a scene far from the origin
// keeps the precision of one near it (floats near 1e3 have steps of 6e-5; near the
// viewer they have steps of 1e-7 of the distance).
#pragma once

#include "hierarchy/SceneHierarchy.h"
#include "scene/Scene.h"
#include "shader/ShaderCapacities.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rt {

// Each struct mirrors the one of the same name in glsl.frag's uniform blocks (std140:
// every member is a 16-byte vector, so std140's array stride is the C++ struct's size).
struct GpuMaterial {
    glm::vec4 ambientPhong; // xyz ambient, w phong_factor
    glm::vec4 diffuseEta; // xyz diffuse, w eta
    glm::vec4 specularShininess; // xyz specular, w shininess
    glm::ivec4 textureIndex; // x texture or -1
};
struct GpuSphere {
    glm::vec4 centerRadius;
    glm::vec4 anchor; // xyz: sphereAnchor, relative to the packing origin
    glm::ivec4 materialIndex;
};
struct GpuPlane {
    glm::vec4 pointMaterial; // w: material index as a float (exact below 2^24)
    glm::vec4 width;
    glm::vec4 height;
    glm::vec4 normal;
};
struct GpuBox {
    glm::vec4 minMaterial; // w: material index as a float (glsl.frag meets its faces by a slab test)
    glm::vec4 max;
};
struct GpuLight {
    glm::vec4 positionRadius;
    glm::vec4 colorSamples; // w: shadow samples
};
struct GpuTexture {
    glm::ivec4 offsetSize; // x first texel, y width, z height
};

// std140 as glsl.frag's blocks declare it (scene_buffers.glsl): 16-byte members, no
// padding, so an array's stride is sizeof. A member added on one side only breaks these.
static_assert(sizeof(GpuMaterial) == 64 && offsetof(GpuMaterial, textureIndex) == 48, "GpuMaterial std140");
static_assert(sizeof(GpuSphere) == 48 && offsetof(GpuSphere, anchor) == 16 && offsetof(GpuSphere, materialIndex) == 32,
    "GpuSphere std140");
static_assert(sizeof(GpuPlane) == 64 && offsetof(GpuPlane, normal) == 48, "GpuPlane std140");
static_assert(sizeof(GpuBox) == 32 && offsetof(GpuBox, max) == 16, "GpuBox std140");
static_assert(sizeof(GpuLight) == 32 && offsetof(GpuLight, colorSamples) == 16, "GpuLight std140");
static_assert(sizeof(GpuTexture) == 16, "GpuTexture std140");

// The hierarchy's records are read by hierarchy.glsl as RGBA32I buffer-texture texels, 16
// bytes each, in the order std430 would lay them out (each int fills its vec3's fourth
// word); the asserts pin that order, which the shader's *_at functions unpack.

// A node of the bounding hierarchy, two texels: bounds relative to the camera, rounded
// outward (packHierarchy).
struct GpuNode {
    glm::vec3 lo;
    int skip; // the next node once this one is missed or done; -1: the end
    glm::vec3 hi;
    int leaf; // first << 6 | count << 2 | kind; count 0: an inner node
};
static_assert(sizeof(GpuNode) == 32 && offsetof(GpuNode, skip) == 12 && offsetof(GpuNode, hi) == 16
        && offsetof(GpuNode, leaf) == 28,
    "GpuNode std430");

// A triangle as hierarchy.glsl's walk tests it, three texels: vertices relative to the
// camera, its object number (docs/views.md), material and the index of its
// GpuTriangleShading, read once for the nearest hit after the walk.
struct GpuTriangle {
    glm::vec3 a;
    int object;
    glm::vec3 b;
    int material;
    glm::vec3 c;
    int shading;
};
static_assert(sizeof(GpuTriangle) == 48 && offsetof(GpuTriangle, object) == 12 && offsetof(GpuTriangle, b) == 16
        && offsetof(GpuTriangle, material) == 28 && offsetof(GpuTriangle, c) == 32
        && offsetof(GpuTriangle, shading) == 44,
    "GpuTriangle std430");
// What only the hit triangle needs: the vertex normals (xyz) with the u of each vertex
// (w), and the three v.
struct GpuTriangleShading {
    glm::vec4 normalU[3];
    glm::vec4 v;
};
static_assert(sizeof(GpuTriangleShading) == 64 && offsetof(GpuTriangleShading, v) == 48, "GpuTriangleShading std430");

struct PackedScene {
    std::vector<GpuMaterial> materials;
    std::vector<GpuSphere> spheres;
    std::vector<GpuPlane> planes;
    std::vector<GpuBox> boxes;
    std::vector<GpuLight> lights;
};

// Geometry and lights relative to origin (the camera's position), materials as they
// are: re-packed whenever the camera moves. Only the kinds of object asked for: the
// others go through the hierarchy (packHierarchy).
PackedScene packScene(const Scene &scene, const glm::dvec3 &origin, ObjectKinds objects = {});
// One sphere as packScene and packHierarchy pack it: a moving sphere is re-packed alone.
GpuSphere packSphere(const Sphere &sphere, const glm::dvec3 &origin);
// The point of the sphere's surface nearest the camera, relative to it (the camera at
// the origin of the packed scene), in double: glsl.frag's line_sphere_intersection
// measures origins from it, since float keeps |O - C| only to half an ulp of R.
glm::dvec3 sphereAnchor(const glm::dvec3 &centerFromCamera, double radius);
// One triangle relative to origin, shifted in double then rounded once per coordinate. A
// triangle that float rounding makes degenerate (its float vertices collinear) comes out
// as a point (all three at its first vertex), which the watertight test never hits (its
// edge functions are exactly 0: raytrace_shaders/triangles.glsl).
GpuTriangle packTriangle(const TracedTriangle &triangle, const glm::dvec3 &origin, int shading);

// The hierarchy's nodes and the objects in leaf order (hierarchy.glsl's buffers),
// relative to origin like packScene's. A node's float bounds contain its float objects:
// each bound is rounded outward from double and widened by 2^-20 of the node's largest
// coordinate, far above the rounding of the objects' float coordinates and of the slab test.
// The objects carry their number in the scene (for the object-id view): a sphere's
// materialIndex.y, a plane's width.w, a box's max.w, a triangle's object.
struct PackedHierarchy {
    std::vector<GpuNode> nodes; // the hierarchy's nodes, in its depth-first layout
    std::vector<GpuSphere> spheres;
    std::vector<GpuPlane> planes;
    std::vector<GpuBox> boxes;
    std::vector<GpuTriangle> triangles;
    std::vector<GpuTriangleShading> triangleShading; // triangles[i].shading's
};
PackedHierarchy packHierarchy(const Scene &scene, const SceneHierarchy &hierarchy, const glm::dvec3 &origin);

// The textures and the skybox, packed once per scene (they do not move with the camera).
struct PackedTextures {
    std::vector<GpuTexture> textures;
    std::vector<glm::vec4> texels; // all textures' RGB texels, top row first, then the skybox's
    // The skybox's six faces in texels, in GL_TEXTURE_CUBE_MAP_POSITIVE_X + i order, each
    // side x side, top row first: x the first texel of face 0, y the side (0: no skybox).
    glm::ivec2 skyFaces {0, 0};
};
PackedTextures packTextures(const Scene &scene);
// How many texels packTextures packs for the scene.
std::size_t packedTexelCount(const Scene &scene);

// The contract's pinhole camera for an image of aspect W/H, as the shader uses it:
// direction = normalize(x * right + y * up + forward) for x, y in [-1, 1], with right
// and up already scaled by aspect * tan(fov/2) and tan(fov/2).
struct CameraFrame {
    glm::vec3 right, up, forward;
};
CameraFrame cameraFrame(const Camera &camera, double aspect);

} // namespace rt
