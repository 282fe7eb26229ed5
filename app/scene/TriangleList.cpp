#include "scene/TriangleList.h"

#include <glm/geometric.hpp>

namespace rt {

TriangleList::TriangleList(Data data)
    : m_data(std::make_shared<Data>(std::move(data)))
{
}

TriangleList::TriangleList(std::initializer_list<Triangle> triangles)
{
    for (const Triangle &triangle : triangles)
        push_back(triangle);
}

Triangle TriangleList::operator[](std::size_t i) const
{
    const Data &d = *m_data;
    const Indexed &t = d.triangles[i];
    Triangle triangle;
    triangle.vertices = vertices(i);
    triangle.mesh = t.mesh;
    if (t.normal[0] >= 0) {
        for (std::size_t k = 0; k < 3; ++k)
            triangle.normals[k] = d.normals[static_cast<std::size_t>(t.normal[k])];
    } else {
        // The loader's geometric normal, computed the same way (the same bits).
        const glm::dvec3 cross
            = glm::cross(triangle.vertices[1] - triangle.vertices[0], triangle.vertices[2] - triangle.vertices[0]);
        const glm::dvec3 normal = cross / glm::length(cross);
        triangle.normals = {normal, normal, normal};
    }
    if (t.uv[0] >= 0) {
        for (std::size_t k = 0; k < 3; ++k)
            triangle.uvs[k] = d.uvs[static_cast<std::size_t>(t.uv[k])];
    }
    return triangle;
}

void TriangleList::push_back(const Triangle &triangle)
{
    Data &d = mutableData();
    Indexed indexed;
    for (std::size_t k = 0; k < 3; ++k) {
        indexed.position[k] = static_cast<int>(d.positions.size());
        d.positions.push_back(triangle.vertices[k]);
        indexed.normal[k] = static_cast<int>(d.normals.size());
        d.normals.push_back(triangle.normals[k]);
        indexed.uv[k] = static_cast<int>(d.uvs.size());
        d.uvs.push_back(triangle.uvs[k]);
    }
    indexed.mesh = triangle.mesh;
    d.triangles.push_back(indexed);
}

void TriangleList::set(std::size_t i, const Triangle &triangle)
{
    // Corners of its own at the end; the old ones stay unused.
    push_back(triangle);
    Data &d = mutableData();
    d.triangles.at(i) = d.triangles.back();
    d.triangles.pop_back();
}

void TriangleList::reserve(std::size_t triangles)
{
    Data &d = mutableData();
    d.triangles.reserve(triangles);
}

const TriangleList::Data &TriangleList::data() const
{
    static const Data none;
    return m_data ? *m_data : none;
}

TriangleList TriangleList::Weak::lock() const
{
    TriangleList list;
    list.m_data = m_data.lock();
    return list;
}

TriangleList::Weak TriangleList::weak() const
{
    Weak weak;
    weak.m_data = m_data;
    return weak;
}

std::size_t TriangleList::byteSize() const
{
    const Data &d = data();
    return d.positions.size() * sizeof(glm::dvec3) + d.normals.size() * sizeof(glm::dvec3)
        + d.uvs.size() * sizeof(glm::dvec2) + d.triangles.size() * sizeof(Indexed);
}

TriangleList::Data &TriangleList::mutableData()
{
    if (!m_data || m_data.use_count() > 1)
        m_data = std::make_shared<Data>(m_data ? *m_data : Data {});
    return *m_data; // the arrays' only owner now: changing them changes no other list
}

} // namespace rt
