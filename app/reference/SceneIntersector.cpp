#include "reference/SceneIntersector.h"

#include "reference/PlaneIntersection.h"
#include "reference/RayOffset.h"
#include "reference/SphereIntersection.h"

#include <glm/geometric.hpp>

#include <limits>

namespace rt::reference {

SceneIntersector::SceneIntersector(const Scene &scene)
    : m_spheres(scene.spheres)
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
    // Nearest surface over all spheres and planes; on a tie the one found first stays.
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
    if (!nearestSphere && !nearestPlane)
        return std::nullopt;

    // Surface attributes of the nearest surface.
    SurfaceHit hit;
    hit.t = nearest;
    hit.point = ray.at(nearest);
    if (nearestPlane) {
        hit.normal = nearestPlane->normal;
        hit.material = nearestPlane->plane.material;
        hit.object = nearestPlane->object;
        hit.textureUv = {planeHit.u, planeHit.v};
    } else {
        hit.normal = (hit.point - nearestSphere->center) / nearestSphere->radius;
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
    return false;
}

} // namespace rt::reference
