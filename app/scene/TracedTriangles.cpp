#include "scene/TracedTriangles.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <stdexcept>
#include <string>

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

TracedTriangleList::TracedTriangleList(const Scene &scene)
    : m_meshTriangles(scene.triangles)
{
    const int firstMeshObject = static_cast<int>(scene.spheres.size() + scene.planes.size() + scene.boxes.size());
    for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
        m_meshMaterial.push_back(scene.meshes[m].material);
        m_meshObject.push_back(firstMeshObject + static_cast<int>(m));
    }
    const int firstBoxObject = static_cast<int>(scene.spheres.size() + scene.planes.size());
    for (std::size_t b = 0; b < scene.boxes.size(); ++b) {
        if (!tracedAsTriangles(scene.boxes[b]))
            continue;
        const std::array<TracedTriangle, 12> triangles
            = boxTriangles(scene.boxes[b], firstBoxObject + static_cast<int>(b));
        m_boxTriangles.insert(m_boxTriangles.end(), triangles.begin(), triangles.end());
    }
}

TracedTriangle TracedTriangleList::operator[](std::size_t i) const
{
    if (i >= m_meshTriangles.size())
        return m_boxTriangles[i - m_meshTriangles.size()];
    const Triangle t = m_meshTriangles[i];
    const auto mesh = static_cast<std::size_t>(t.mesh);
    return {t.vertices, t.normals, t.uvs, m_meshMaterial[mesh], m_meshObject[mesh]};
}

TracedTriangle TracedTriangleList::at(std::size_t i) const
{
    if (i >= size())
        throw std::out_of_range("TracedTriangleList::at: " + std::to_string(i) + " of " + std::to_string(size()));
    return (*this)[i];
}

bool TracedTriangleList::sameAs(const TracedTriangleList &other) const
{
    const auto sameTriangle = [](const TracedTriangle &a, const TracedTriangle &b) {
        return a.vertices == b.vertices && a.normals == b.normals && a.uvs == b.uvs && a.material == b.material
            && a.object == b.object;
    };
    const bool sameMeshes = m_meshTriangles.empty() ? other.m_meshTriangles.empty()
                                                    : m_meshTriangles.sharesDataWith(other.m_meshTriangles);
    return sameMeshes && m_meshMaterial == other.m_meshMaterial && m_meshObject == other.m_meshObject
        && std::equal(m_boxTriangles.begin(), m_boxTriangles.end(), other.m_boxTriangles.begin(),
            other.m_boxTriangles.end(), sameTriangle);
}

bool hasTracedTriangles(const Scene &scene)
{
    return !scene.triangles.empty() || axisAlignedBoxCount(scene) < static_cast<int>(scene.boxes.size());
}

} // namespace rt
