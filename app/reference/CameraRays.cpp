#include "reference/CameraRays.h"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>

namespace rt::reference {

namespace {
// The fractional part of the golden ratio, (sqrt(5) - 1) / 2: the conventions' lattice step
// that spreads any number of samples evenly over the pixel's height.
constexpr double goldenRatioFraction = 0.6180339887498949;
} // namespace

PixelOffset pixelSampleOffset(int k, int n)
{
    // Rank-1 lattice: x stratified in n columns, y stepped by the golden ratio.
    const double y = 0.5 + k * goldenRatioFraction;
    return {(k + 0.5) / n, y - std::floor(y)};
}

CameraRays::CameraRays(const Camera &camera, int width, int height)
    : m_position(camera.position)
    , m_forward(glm::normalize(camera.target - camera.position))
    , m_right(glm::normalize(glm::cross(m_forward, camera.up)))
    , m_up(glm::cross(m_right, m_forward))
    , m_width(width)
    , m_height(height)
    , m_tanHalfFov(std::tan(glm::radians(camera.fovYDegrees) / 2.0))
{
}

Ray CameraRays::ray(int i, int j, PixelOffset offset) const
{
    // The contract's image-plane coordinates at distance 1 along F; fov_y is the full angle.
    const double x = (2.0 * (i + offset.x) / m_width - 1.0) * (m_width / m_height) * m_tanHalfFov;
    const double y = (1.0 - 2.0 * (j + offset.y) / m_height) * m_tanHalfFov;
    return {m_position, glm::normalize(x * m_right + y * m_up + m_forward)};
}

} // namespace rt::reference
