// World points to image points through the contract's pinhole camera: the inverse of the
// primary rays (reference/CameraRays, docs/scene-format.md, "Camera"), so that a point on
// the ray through pixel (i, j) at sub-pixel (ox, oy) lands at image point (i + ox, j + oy),
// j counted from the top row. Image points are in the units of width and height (the
// window's logical pixels, an image's pixels).
#pragma once

#include "scene/Scene.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <optional>
#include <utility>

namespace rt {

class ViewProjection {
public:
    // Points nearer than this along the view direction are clipped away (the camera's own
    // position, where a primary ray starts, projects nowhere).
    static constexpr double nearDistance = 1e-3;

    ViewProjection(const Camera &camera, double width, double height);

    // The image point of a world point in front of the near plane; nothing behind it.
    std::optional<glm::dvec2> project(const glm::dvec3 &point) const;
    // The part of segment a-b in front of the near plane, projected; nothing if none is.
    std::optional<std::pair<glm::dvec2, glm::dvec2>> projectSegment(const glm::dvec3 &a, const glm::dvec3 &b) const;

private:
    double depth(const glm::dvec3 &point) const;
    // The image point of a point at depth > 0 (not checked).
    glm::dvec2 imagePoint(const glm::dvec3 &point) const;

    glm::dvec3 m_position, m_forward, m_right, m_up;
    double m_width, m_height, m_tanHalfFov;
};

} // namespace rt
