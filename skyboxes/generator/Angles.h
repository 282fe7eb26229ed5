// Azimuth and elevation of a direction, the coordinates the sky models are painted in.
//
// World up is +Y (the scene format). Azimuth is measured from -Z (where the sample
// scenes' cameras look) toward +X, so a scene's default view is at azimuth 0.
#pragma once

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <cmath>

namespace rt::skygen {

constexpr double pi = 3.14159265358979323846;

inline double radians(double degrees)
{
    return degrees * (pi / 180.0);
}

inline double azimuthOf(const glm::dvec3 &d)
{
    return std::atan2(d.x, -d.z);
}

inline double elevationOf(const glm::dvec3 &d)
{
    return std::asin(glm::clamp(d.y, -1.0, 1.0));
}

inline glm::dvec3 directionAt(double azimuth, double elevation)
{
    return {std::cos(elevation) * std::sin(azimuth), std::sin(elevation), -std::cos(elevation) * std::cos(azimuth)};
}

// The angle between two unit vectors, accurate near 0 too (where acos loses precision,
// and where the sun's disc edge lies).
inline double angleBetween(const glm::dvec3 &a, const glm::dvec3 &b)
{
    return 2.0 * std::atan2(glm::length(a - b), glm::length(a + b));
}

} // namespace rt::skygen
