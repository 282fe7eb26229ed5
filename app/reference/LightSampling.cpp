#include "reference/LightSampling.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace rt::reference {

namespace {
// The golden angle pi (3 - sqrt(5)) in radians: successive Vogel spiral points turn by it,
// which spreads any number of them evenly over the disc.
constexpr double goldenAngle = 2.399963229728653;
} // namespace

DiscBasis discBasis(const glm::dvec3 &w)
{
    // Duff et al. 2017: sign picks the hemisphere of w.z so that a never divides by ~0.
    const double sign = std::copysign(1.0, w.z);
    const double a = -1.0 / (sign + w.z);
    const double b = w.x * w.y * a;
    return {{1.0 + sign * w.x * w.x * a, sign * b, -sign * w.x}, {b, sign + w.y * w.y * a, -w.y}};
}

int shadowRayCount(const Light &light)
{
    return light.radius > 0.0 ? light.samples : 1;
}

glm::dvec3 lightSamplePoint(const Light &light, const glm::dvec3 &shadingPoint, int k)
{
    // A point light is its own only sample.
    if (light.radius <= 0.0)
        return light.position;

    // Vogel spiral: sample k at radius r sqrt((k + 0.5) / m) (equal area per sample) and
    // angle k times the golden angle, on the disc facing the shading point.
    const DiscBasis basis = discBasis(glm::normalize(light.position - shadingPoint));
    const double m = shadowRayCount(light);
    const double radius = light.radius * std::sqrt((k + 0.5) / m);
    const double phi = k * goldenAngle;
    return light.position + radius * (std::cos(phi) * basis.s + std::sin(phi) * basis.t);
}

} // namespace rt::reference
