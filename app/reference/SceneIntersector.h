// The nearest surface along a ray, and whether anything lies between two points.
//
// Surfaces are the scene's spheres, its planes, the six faces of each box (rt::boxFaces:
// planes of the box's material whose width x height points out, its transform applied)
// and the meshes' triangles (in a TriangleHierarchy of their own).
#pragma once

#include "reference/Ray.h"
#include "reference/TextureLookup.h"
#include "reference/TriangleHierarchy.h"
#include "scene/Scene.h"

#include <optional>
#include <vector>

namespace rt::reference {

struct SurfaceHit {
    double t = 0.0; // distance along the (unit) ray direction
    glm::dvec3 point {0.0}; // ray.at(t)
    glm::dvec3 normal {0.0}; // unit outward geometric normal N_g, not yet turned against the ray
    // The unit shading normal N_s on N_g's side (docs/tracing-conventions.md, "Triangles"):
    // a smooth triangle's interpolated vertex normals; N_g itself for every other surface.
    glm::dvec3 shadingNormal {0.0};
    int material = 0; // index into Scene::materials
    int object = 0; // spheres, then planes, then boxes, then meshes, in file order (the object-id view)
    TextureCoords textureUv; // where the surface's texture is read
    double minOffset = 0.0; // eps_S, the least offset of a ray leaving it (reference/RayOffset.h)
};

class SceneIntersector {
public:
    // Keeps references to the scene's spheres, triangles and meshes, which must outlive the intersector.
    explicit SceneIntersector(const Scene &scene);

    // The nearest hit with t > 0, or nothing.
    std::optional<SurfaceHit> closestHit(const Ray &ray) const;

    // Whether some surface is hit at a distance strictly between 0 and maxDistance
    // (docs/tracing-conventions.md, "Shadow rays": every material blocks).
    bool blocked(const Ray &ray, double maxDistance) const;

private:
    struct PlaneSurface {
        Plane plane;
        glm::dvec3 normal; // normalize(width x height)
        int object; // SurfaceHit::object of the plane or of the face's box
    };

    const std::vector<Sphere> &m_spheres;
    std::vector<PlaneSurface> m_planes; // the scene's planes, then every box's six faces
    const TriangleList &m_triangles;
    const std::vector<Mesh> &m_meshes;
    TriangleHierarchy m_triangleHierarchy;
    int m_firstMeshObject; // the object number of mesh 0: after every sphere, plane and box
};

} // namespace rt::reference
