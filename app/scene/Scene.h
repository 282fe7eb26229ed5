// The validated scene: what every renderer (GLSL tracer, CPU reference, window) reads.
//
// A Scene is only ever produced by SceneLoader, which enforces the scene format
// (docs/scene-format.md). Renderers may assume
// every invariant listed here: radii > 0, non-degenerate planes, min < max on
// boxes, material indices in range, images loaded and square where required.
// Coordinates are world units in double precision; the GPU path shifts them by
// the camera position before converting to float (see gl/SceneBuffers).
#pragma once

#include "image/Image.h"
#include "scene/TriangleList.h"
#include "skybox/CubeMap.h"

#include <glm/mat3x3.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace rt {

// Limits that keep a hostile file harmless. The loader refuses anything above them
// with a clear message; the shader's fixed-size arrays are sized from them.
namespace limits {
// Objects: what the bounding hierarchy serves within the first-frame budget (docs/performance.md).
constexpr int maxSpheres = 262144;
constexpr int maxPlanes = 65536;
constexpr int maxBoxes = 262144;
// Meshes (docs/scene-format.md, "Meshes"): the triangles of all of a scene's meshes
// together, and the bytes of all its OBJ files (a million triangles with normals and
// texture coordinates is about 130 MB of OBJ text). A smooth triangle of a closed mesh
// takes about 72 bytes in Scene (TriangleList.h).
constexpr int maxMeshes = 256;
constexpr int maxTriangles = 1 << 20; // 1 048 576
constexpr long long maxSceneMeshFileBytes = 256LL * 1024 * 1024;
constexpr int maxLights = 16;
constexpr int maxMaterials = 256;
constexpr int maxTextures = 16;
constexpr int maxLightSamples = 256;
constexpr int maxSamplesPerPixel = 256;
constexpr int maxDepth = 64;
constexpr int maxQueueSize = 64;
constexpr int maxImageSide = 4096;
constexpr int maxJsonNesting = 16;
// Room for the object limits: a sphere is about 70 bytes of JSON.
constexpr long long maxSceneFileBytes = 32LL * 1024 * 1024;
// The budget all of a scene's images share, textures and skybox faces together
// (docs/image-loading.md): 32 Mi texels is 384 MiB of decoded float RGB, room for a
// 2048-pixel skybox and a few large textures; the bytes of all image files; and the wall
// time to load them, so that a hostile or slow file cannot stall a load for long.
constexpr long long maxSceneTexels = 32LL * 1024 * 1024;
constexpr long long maxSceneImageFileBytes = 256LL * 1024 * 1024;
constexpr int maxImageLoadMilliseconds = 10000;
} // namespace limits

struct Camera {
    glm::dvec3 position {0.0};
    glm::dvec3 target {0.0, 0.0, -1.0};
    glm::dvec3 up {0.0, 1.0, 0.0};
    double fovYDegrees = 45.0; // full vertical field of view
};

struct Light {
    glm::dvec3 position {0.0};
    glm::dvec3 color {1.0};
    double radius = 0.0; // 0: point light (hard shadows); > 0: spherical area light
    int samples = 1; // shadow rays per shading point when radius > 0
};

struct Material {
    std::string name;
    double phongFactor = 0.0; // share of the local (Phong) term, in [0, 1]
    double eta = 0.0; // 0: perfect mirror; > 0: dielectric of relative index eta
    glm::dvec3 ambient {0.0};
    glm::dvec3 diffuse {0.0};
    glm::dvec3 specular {0.0};
    double shininess = 1.0;
    int texture = -1; // index into Scene::textures, or -1; the texture replaces diffuse
};

struct Sphere {
    glm::dvec3 center {0.0}; // at time 0 when the sphere moves (Scene::motions)
    double radius = 1.0;
    int material = 0;
};

// A sphere's bounce (scene format, "Motion"): it falls under gravity from where its
// `center` puts it at time 0 and bounces on the floor y = floor with a coefficient of
// restitution. motion/SceneAtTime turns it into the sphere's centre at a time.
struct Bounce {
    double velocity = 0.0; // upward speed at time 0
    double restitution = 1.0; // rebound speed / impact speed, in [0, 1]
    double gravity = 9.81; // downward acceleration, > 0
    double floor = 0.0; // the height of the floor the ball's bottom meets
};

// How one sphere moves. Later kinds of motion join as further members, at most one of
// them set (the loader sees to it).
struct SphereMotion {
    int sphere = 0; // index into Scene::spheres
    Bounce bounce;
};

// The materials the window's keys 1, 2, ... choose for one sphere (its key_materials).
struct KeyMaterials {
    int sphere = 0; // index into Scene::spheres
    std::vector<int> materials; // indices into Scene::materials, 1 to 9 of them
};

// A bounded parallelogram from point spanned by width and height. Its outward
// normal is normalize(width x height); both sides are surfaces.
struct Plane {
    glm::dvec3 point {0.0};
    glm::dvec3 width {1.0, 0.0, 0.0};
    glm::dvec3 height {0.0, 1.0, 0.0};
    int material = 0;
};

// An affine map from an object's own coordinates to the world (scene format,
// "Transforms"): world = linear * own + translation. The loader refuses a singular one, so
// it always has an inverse.
struct Transform {
    glm::dmat3 linear {1.0};
    glm::dvec3 translation {0.0};
};
glm::dvec3 transformPoint(const Transform &transform, const glm::dvec3 &point);
glm::dvec3 transformVector(const Transform &transform, const glm::dvec3 &vector);
// A surface normal carried to the world: the inverse transpose of linear, normalised.
glm::dvec3 transformNormal(const Transform &transform, const glm::dvec3 &normal);
// Whether the map mirrors (det linear < 0): it then turns a surface's winding around.
bool mirrors(const Transform &transform);

// Box: the six bounded planes of its faces, normals outward. min and max are in the
// box's own coordinates; without a transform those are the world's (axis-aligned).
struct Box {
    glm::dvec3 min {0.0};
    glm::dvec3 max {1.0};
    int material = 0;
    std::optional<Transform> transform {}; // empty: axis-aligned in world coordinates
};

// A triangle mesh read from an OBJ file (scene format, "Meshes").
struct Mesh {
    std::string file; // as the scene file names it, for messages
    int material = 0;
    Transform transform; // own (the OBJ file's) coordinates to the world
    int firstTriangle = 0; // its triangles are Scene::triangles[first .. first + count)
    int triangleCount = 0;
};

// The box's six faces as planes whose width x height points out of the box,
// in the order -X +X -Y +Y -Z +Z; in world coordinates (the box's transform applied, and
// width and height swapped under a mirroring one, so that they still point out).
std::array<Plane, 6> boxFaces(const Box &box);

enum class Shading { RayTrace, Phong };

struct RenderSettings {
    int maxDepth = 8;
    int queueSize = 16;
    double minPower = 0.001;
    int samplesPerPixel = 1;
    Shading shading = Shading::RayTrace;
};

struct Scene {
    std::string fileName; // as given by the user, for messages
    // The top-level extra.title and extra.description when they are strings, else empty:
    // what the window's scene gallery shows. They never change the picture.
    std::string title, description;
    Camera camera;
    std::optional<CubeMap> skybox; // empty: black background
    glm::dvec3 ambient {0.0};
    std::vector<Light> lights;
    std::vector<Material> materials;
    std::vector<Image> textures;
    std::vector<Sphere> spheres;
    std::vector<Plane> planes;
    std::vector<Box> boxes;
    std::vector<Mesh> meshes;
    // All meshes' triangles, mesh after mesh, indexed into shared vertex arrays: copies of a
    // Scene share them (TriangleList.h).
    TriangleList triangles;
    // The spheres that move, ascending by sphere index, one entry per moving sphere; the
    // others stand still. Kept apart from Sphere so that still scenes and every
    // renderer's sphere data are untouched by motion.
    std::vector<SphereMotion> motions;
    std::vector<KeyMaterials> keyMaterials; // ascending by sphere index
    RenderSettings render;
};

} // namespace rt
