#include "scene/TracedTriangles.h"

#include <glm/geometric.hpp>

#include <algorithm>

namespace rt {

std::array<TracedTriangle, 12> boxTriangles(const Box &box, int object)
{
    const glm::dvec2 corner00(0.0, 0.0), corner10(1.0, 0.0), corner11(1.0, 1.0), corner01(0.0, 1.0);
    std::array<TracedTriangle, 12> triangles;
    const std::array<Plane, 6> faces = boxFaces(box);
    for (std::size_t f = 0; f < faces.size(); ++f) {
        const Plane &face = faces[f];
        const glm::dvec3 normal = glm::normalize(glm::cross(face.width, face.height));
        const glm::dvec3 p00 = face.point, p10 = face.point + face.width, p01 = face.point + face.height;
        const glm::dvec3 p11 = p10 + face.height;
        triangles[2 * f]
            = {{p00, p10, p11}, {normal, normal, normal}, {corner00, corner10, corner11}, box.material, object};
        triangles[2 * f + 1]
            = {{p00, p11, p01}, {normal, normal, normal}, {corner00, corner11, corner01}, box.material, object};
    }
    return triangles;
}

bool tracedAsTriangles(const Box &box)
{
    return box.transform.has_value();
}

int axisAlignedBoxCount(const Scene &scene)
{
    return static_cast<int>(
        std::count_if(scene.boxes.begin(), scene.boxes.end(), [](const Box &box) { return !tracedAsTriangles(box); }));
}

std::vector<TracedTriangle> tracedTriangles(const Scene &scene)
{
    std::vector<TracedTriangle> traced;
    const int boxTriangleCount = 12 * (static_cast<int>(scene.boxes.size()) - axisAlignedBoxCount(scene));
    traced.reserve(scene.triangles.size() + static_cast<std::size_t>(boxTriangleCount));
    const int firstMeshObject = static_cast<int>(scene.spheres.size() + scene.planes.size() + scene.boxes.size());
    for (const Triangle &t : scene.triangles) {
        const int material = scene.meshes.at(static_cast<std::size_t>(t.mesh)).material;
        traced.push_back({t.vertices, t.normals, t.uvs, material, firstMeshObject + t.mesh});
    }
    const int firstBoxObject = static_cast<int>(scene.spheres.size() + scene.planes.size());
    for (std::size_t b = 0; b < scene.boxes.size(); ++b) {
        if (!tracedAsTriangles(scene.boxes[b]))
            continue;
        const std::array<TracedTriangle, 12> triangles
            = boxTriangles(scene.boxes[b], firstBoxObject + static_cast<int>(b));
        traced.insert(traced.end(), triangles.begin(), triangles.end());
    }
    return traced;
}

bool hasTracedTriangles(const Scene &scene)
{
    return !scene.triangles.empty() || axisAlignedBoxCount(scene) < static_cast<int>(scene.boxes.size());
}

} // namespace rt
