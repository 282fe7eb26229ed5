// Primary rays: the contract's pinhole camera and the conventions' sub-pixel samples.
//
// docs/scene-format.md, "Camera": pixel (i, j), j = 0 the top row, looks along
// normalize(x R + y U + F). docs/tracing-conventions.md, "Pixels and samples": sample k
// of n sits at (i + ox, j + oy) with a golden-ratio rank-1 lattice, the pixel centre for n = 1.
#pragma once

#include "reference/Ray.h"
#include "scene/Scene.h"

namespace rt::reference {

// Sub-pixel offset of one sample, each coordinate in [0, 1).
struct PixelOffset {
    double x = 0.5;
    double y = 0.5;
};

// Sample k of n: ox = (k + 0.5) / n, oy = fract(0.5 + k * (golden ratio - 1)).
PixelOffset pixelSampleOffset(int k, int n);

class CameraRays {
public:
    CameraRays(const Camera &camera, int width, int height);

    // The ray through image point (i + offset.x, j + offset.y), j counted from the top row.
    Ray ray(int i, int j, PixelOffset offset) const;

private:
    glm::dvec3 m_position;
    glm::dvec3 m_forward; // F = normalize(target - position)
    glm::dvec3 m_right; // R = normalize(F x up)
    glm::dvec3 m_up; // U = R x F
    double m_width;
    double m_height;
    double m_tanHalfFov;
};

} // namespace rt::reference
