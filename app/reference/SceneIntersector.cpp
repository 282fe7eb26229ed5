#include "reference/SceneIntersector.h"

#include "reference/PlaneIntersection.h"
#include "reference/RayOffset.h"
#include "reference/SphereIntersection.h"
#include "reference/TriangleSurface.h"

#include <glm/geometric.hpp>

#include <limits>

namespace rt::reference {

SceneIntersector::SceneIntersector(const Scene &scene)
    : m_spheres(scene.spheres)
    , m_triangles(scene.triangles)
    , m_meshes(scene.meshes)
    , m_triangleHierarchy(scene.triangles)
    , m_firstMeshObject(static_cast<int>(scene.spheres.size() + scene.planes.size() + scene.boxes.size()))
{
    // Boxes are their faces: one list of planes serves both.
    int object = static_cast<int>(scene.spheres.size());
    const auto addPlane = [this](const Plane &plane, int planeObject) {
        m_planes.push_back({plane, glm::normalize(glm::cross(plane.width, plane.height)), planeObject});
    };
    for (const Plane &plane : scene.planes)
        addPlane(plane, object++);
    for (const Box &box : scene.boxes) {
        for (const Plane &face : boxFaces(box))
            addPlane(face, object);
        ++object;
    }
}

std::optional<SurfaceHit> SceneIntersector::closestHit(const Ray &ray) const
{
    // Nearest surface over all spheres, planes and triangles; on a tie the one found first stays.
    double nearest = std::numeric_limits<double>::infinity();
    const Sphere *nearestSphere = nullptr;
    const PlaneSurface *nearestPlane = nullptr;
    PlaneHit planeHit;
    for (const Sphere &sphere : m_spheres) {
        const std::optional<double> t = intersectSphere(ray, sphere.center, sphere.radius);
        if (t && *t < nearest) {
            nearest = *t;
            nearestSphere = &sphere;
        }
    }
    for (const PlaneSurface &surface : m_planes) {
        const std::optional<PlaneHit> hit
            = intersectPlane(ray, surface.plane.point, surface.plane.width, surface.plane.height);
        if (hit && hit->t < nearest) {
            nearest = hit->t;
            nearestSphere = nullptr;
            nearestPlane = &surface;
            planeHit = *hit;
        }
    }
    const std::optional<IndexedTriangleHit> triangleHit = m_triangleHierarchy.closestHit(ray, nearest);
    if (triangleHit)
        nearest = triangleHit->hit.t;
    else if (!nearestSphere && !nearestPlane)
        return std::nullopt;

    // Surface attributes of the nearest surface.
    SurfaceHit hit;
    hit.t = nearest;
    hit.point = ray.at(nearest);
    if (triangleHit) {
        // Two normals and interpolated uvs (conventions, "Triangles"); eps_S = 0 as for planes.
        const Triangle triangle = m_triangles[static_cast<std::size_t>(triangleHit->triangle)];
        const glm::dvec3 &barycentric = triangleHit->hit.barycentric;
        hit.normal = triangleGeometricNormal(triangle);
        hit.shadingNormal = triangleShadingNormal(triangle, barycentric, hit.normal);
        hit.material = m_meshes[static_cast<std::size_t>(triangle.mesh)].material;
        hit.object = m_firstMeshObject + triangle.mesh;
        hit.textureUv = triangleTextureCoords(triangle, barycentric);
    } else if (nearestPlane) {
        hit.normal = nearestPlane->normal;
        hit.shadingNormal = hit.normal;
        hit.material = nearestPlane->plane.material;
        hit.object = nearestPlane->object;
        hit.textureUv = {planeHit.u, planeHit.v};
    } else {
        hit.normal = (hit.point - nearestSphere->center) / nearestSphere->radius;
        hit.shadingNormal = hit.normal;
        hit.material = nearestSphere->material;
        hit.object = static_cast<int>(nearestSphere - m_spheres.data());
        hit.textureUv = sphereTextureCoords(hit.normal);
        hit.minOffset = sphereMinOffset(nearestSphere->radius);
    }
    return hit;
}

bool SceneIntersector::blocked(const Ray &ray, double maxDistance) const
{
    for (const Sphere &sphere : m_spheres) {
        const std::optional<double> t = intersectSphere(ray, sphere.center, sphere.radius);
        if (t && *t < maxDistance)
            return true;
    }
    for (const PlaneSurface &surface : m_planes) {
        const std::optional<PlaneHit> hit
            = intersectPlane(ray, surface.plane.point, surface.plane.width, surface.plane.height);
        if (hit && hit->t < maxDistance)
            return true;
    }
    return m_triangleHierarchy.anyHit(ray, maxDistance);
}

} // namespace rt::reference
