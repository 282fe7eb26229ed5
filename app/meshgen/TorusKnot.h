// A (p, q) torus knot as a closed tube: the curve winds p times around the z axis and q
// times through the torus's hole,
//   C(t) = ((2 + cos qt) cos pt, (2 + cos qt) sin pt, −sin qt),  t in [0, 2π),
// (a torus of radii 2 and 1 about the z axis), and a circle of radius tubeRadius is swept
// along it in the plane normal to the curve.
//
// The tube is a grid of segments steps along the curve by sides steps around it, both
// periodic: 2 · segments · sides triangles, segments · sides positions. Closed. Normals
// are the tube's exact ones (for a circle swept in the normal plane the surface normal is
// the circle's radius direction). Texture coordinates: u along the curve, v around the
// tube, each 0 to 1; the seams have texture coordinates of their own.
//
// The tube stays free of self-intersection while tubeRadius is below the curve's smallest
// radius of curvature and the gaps between its strands; for the (2, 3) knot 0.4 is safe.
#pragma once

#include "meshgen/GeneratedMesh.h"

namespace rt {

struct TorusKnotShape {
    int p = 2, q = 3; // coprime, >= 1: the curve is then a knot (one closed curve)
    double tubeRadius = 0.35;
    int segments = 256; // steps along the curve, >= 3
    int sides = 24; // steps around the tube, >= 3
};

// The knot's curve and its derivative at t.
glm::dvec3 torusKnotPoint(int p, int q, double t);
glm::dvec3 torusKnotTangent(int p, int q, double t);

// Throws std::invalid_argument for p, q, a radius or counts out of range.
GeneratedMesh torusKnot(const TorusKnotShape &shape);

} // namespace rt
