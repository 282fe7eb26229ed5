// A scene's mesh triangles as the loader keeps them: each triangle three indices into
// shared arrays of world positions, unit normals and texture coordinates, so that the
// corners a closed mesh's triangles share are stored once (a smooth knot of a million
// triangles: about 72 bytes a triangle, against 200 for three corners of its own each).
// Copies share the arrays (a Scene is copied by the renderer, the window, the benches):
// copying is cheap, and a copy that nobody changed is recognisably the same triangles
// (sharesDataWith), which lets a reload keep what was built from them. Changing a list
// that shares its arrays copies them first.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <cstddef>
#include <initializer_list>
#include <iterator>
#include <memory>
#include <vector>

namespace rt {

// One triangle of a mesh, in world coordinates (the loader applies the mesh's transform).
// Its outward side is the one its vertices turn counter-clockwise around (OBJ's
// convention): the geometric normal is normalize((v1 - v0) x (v2 - v0)). The loader keeps
// that true under a mirroring transform (it swaps v1 and v2) and drops triangles of zero
// area, so every Triangle has a geometric normal.
struct Triangle {
    std::array<glm::dvec3, 3> vertices {};
    // Unit vertex normals in world coordinates, for smooth shading: the file's where the
    // face gives one at each of its corners, else the geometric normal at all three (flat).
    std::array<glm::dvec3, 3> normals {};
    // Texture coordinates at the vertices: the file's where the face gives them at each of
    // its corners, else (0, 0), (1, 0), (0, 1) (so u, v are the barycentric coordinates).
    std::array<glm::dvec2, 3> uvs {glm::dvec2(0.0, 0.0), glm::dvec2(1.0, 0.0), glm::dvec2(0.0, 1.0)};
    int mesh = 0; // index into Scene::meshes: its material and its object number
};

class TriangleList {
public:
    // A triangle by its corners' indices into Data's arrays. A normal index of -1 (at all
    // three corners) stands for the geometric normal, a uv index of -1 for Triangle's
    // default coordinates.
    struct Indexed {
        std::array<int, 3> position {};
        std::array<int, 3> normal {-1, -1, -1};
        std::array<int, 3> uv {-1, -1, -1};
        int mesh = 0;
    };
    struct Data {
        std::vector<glm::dvec3> positions; // world coordinates
        std::vector<glm::dvec3> normals; // world, unit length
        std::vector<glm::dvec2> uvs;
        std::vector<Indexed> triangles;
    };

    TriangleList() = default;
    // Every index in data must be in range (the loader's are).
    explicit TriangleList(Data data);
    // Triangles with corners of their own each (push_back's).
    TriangleList(std::initializer_list<Triangle> triangles);

    std::size_t size() const { return m_data ? m_data->triangles.size() : 0; }
    bool empty() const { return size() == 0; }
    // Triangle i with its corners filled in (normals and uvs as Triangle documents them).
    Triangle operator[](std::size_t i) const;
    // Only the positions of triangle i's corners: what intersection tests and bounds need.
    std::array<glm::dvec3, 3> vertices(std::size_t i) const
    {
        const Data &d = *m_data;
        const Indexed &t = d.triangles[i];
        return {d.positions[static_cast<std::size_t>(t.position[0])],
            d.positions[static_cast<std::size_t>(t.position[1])], d.positions[static_cast<std::size_t>(t.position[2])]};
    }
    int mesh(std::size_t i) const { return m_data->triangles[i].mesh; }

    // Appends a triangle with corners of its own (its normals and uvs kept as given).
    void push_back(const Triangle &triangle);
    // Replaces triangle i by one with corners of its own.
    void set(std::size_t i, const Triangle &triangle);
    void reserve(std::size_t triangles);

    const Data &data() const;
    // Whether both lists are copies of one list, unchanged since: the same triangles.
    bool sharesDataWith(const TriangleList &other) const { return m_data && m_data == other.m_data; }
    // A handle that keeps nothing alive: lock() gives the list back (sharing its arrays)
    // while some copy of it still lives, else an empty list.
    class Weak {
    public:
        TriangleList lock() const;

    private:
        friend class TriangleList;
        std::weak_ptr<Data> m_data;
    };
    Weak weak() const;
    // The bytes the arrays take (their sizes, not their capacities).
    std::size_t byteSize() const;

    // Iterates by value: *it is a Triangle made from the arrays.
    class const_iterator {
    public:
        using iterator_category = std::forward_iterator_tag;
        using value_type = Triangle;
        using difference_type = std::ptrdiff_t;
        using pointer = void;
        using reference = Triangle;
        const_iterator(const TriangleList *list, std::size_t index)
            : m_list(list)
            , m_index(index)
        {
        }
        Triangle operator*() const { return (*m_list)[m_index]; }
        const_iterator &operator++()
        {
            ++m_index;
            return *this;
        }
        bool operator==(const const_iterator &other) const { return m_index == other.m_index; }
        bool operator!=(const const_iterator &other) const { return m_index != other.m_index; }

    private:
        const TriangleList *m_list;
        std::size_t m_index;
    };
    const_iterator begin() const { return {this, 0}; }
    const_iterator end() const { return {this, size()}; }

private:
    // The arrays, copied first where another list shares them.
    Data &mutableData();

    std::shared_ptr<Data> m_data; // never changed while shared (mutableData copies it first)
};

} // namespace rt
