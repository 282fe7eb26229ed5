// The ball's mesh from the sphere's parametric equation (design document §2.2), pure C++.
//
//   P(u, v) = r (sin v cos u, sin v sin u, cos v),  u in [0, 2 pi), v in [0, pi]
//
// v is the angle from +z, u the angle of the projection on the xy plane from +x. The
// normal is the cross product of the partial derivatives, dP/dv x dP/du, normalised
// (it points outward). v = 0 and v = pi are the poles: the band between them is made
// of quads, the two caps of triangles that meet at the poles.
#pragma once

#include <glm/vec3.hpp>

#include <array>
#include <vector>

namespace rt::bounce {

struct SphereMesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals; // one per position
    // Indices into positions, counter-clockwise seen from outside (OpenGL's front faces).
    std::vector<std::array<int, 3>> poleTriangles;
    std::vector<std::array<int, 4>> bandQuads;
};

// uSteps >= 3 divisions around the z axis, vSteps >= 2 from pole to pole (ustep =
// 2 pi / uSteps, vstep = pi / vSteps). Throws std::invalid_argument otherwise.
SphereMesh makeSphereMesh(float radius, int uSteps, int vSteps);

// The point of parameters (u, v) and its unit normal by the cross product.
glm::dvec3 spherePoint(double radius, double u, double v);
glm::dvec3 sphereNormal(double u, double v);

} // namespace rt::bounce
