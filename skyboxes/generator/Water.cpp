#include "generator/Water.h"

#include "generator/Noise.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <cmath>

namespace rt::skygen {

namespace {

// The ripple height field over the water plane, stretched along x so the ripples run
// across the view like wind-driven wavelets.
double rippleHeight(double x, double z, double length, std::uint32_t seed)
{
    return fbm(glm::dvec3(x / (3.0 * length), z / length, 0.0), 4, seed);
}

} // namespace

glm::dvec3 waterColour(const glm::dvec3 &d, const WaterStyle &style, ColourAbove above)
{
    // Where the ray meets the plane one eye height below: p = d.xz / -d.y.
    const double down = std::max(-d.y, 1e-4);
    const double x = d.x / down, z = d.z / down;
    const double distance = std::sqrt(x * x + z * z);

    // Toward the horizon a texel covers ever more water; the ripples there are drawn
    // longer, in proportion, so a texel still resolves them (as the eye sees a glitter
    // path, not noise).
    const double length = style.rippleLength * (1.0 + distance / 2.0);
    // Surface normal from the height field's gradient (forward differences, a step far
    // below a ripple's length).
    const double h = 0.02 * length;
    const double here = rippleHeight(x, z, length, style.seed);
    const double dhdx = (rippleHeight(x + h, z, length, style.seed) - here) / h;
    const double dhdz = (rippleHeight(x, z + h, length, style.seed) - here) / h;
    const double calm = distance / style.calmDistance;
    const double slope = style.rippleSlope * length / (1.0 + calm * calm);
    const glm::dvec3 n = glm::normalize(glm::dvec3(-slope * dhdx, 1.0, -slope * dhdz));

    glm::dvec3 r = glm::reflect(d, n);
    // A ripple steep enough to send the reflection downward shows the sky just above the horizon.
    r.y = std::max(r.y, 1e-3);
    r = glm::normalize(r);

    // Schlick's approximation for water (F0 = 0.02), floored by the style's murkiness.
    const double cosTheta = glm::clamp(-glm::dot(d, n), 0.0, 1.0);
    const double fresnel = 0.02 + 0.98 * std::pow(1.0 - cosTheta, 5.0);
    const double reflectance = style.minReflectance + (1.0 - style.minReflectance) * fresnel;
    return glm::mix(style.bodyColour, above(r), reflectance);
}

} // namespace rt::skygen
