#include "reference/Optics.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <cmath>

namespace rt::reference {

glm::dvec3 reflect(const glm::dvec3 &incident, const glm::dvec3 &normal)
{
    return incident - 2.0 * glm::dot(incident, normal) * normal;
}

Refraction refraction(const glm::dvec3 &incident, const glm::dvec3 &normal, double eta)
{
    // Incidence angle: cos(theta_i) = -N.I (§5.5), clamped against rounding of unit vectors.
    const double cosI = glm::clamp(-glm::dot(normal, incident), 0.0, 1.0);

    // Snell's law: sin^2(theta_t) = sin^2(theta_i) / eta^2 (§5.5 eq. 1).
    const double sin2T = (1.0 - cosI * cosI) / (eta * eta);

    // Total internal reflection: no angle theta_t has that sine, everything is reflected.
    // The critical angle itself (sin^2 = 1, cos(theta_t) = 0) has rs = rp = 1 and belongs
    // here too, which also keeps a grazing ray at eta = 1 out of rs = 0 / 0 below.
    const bool totalInternalReflection = sin2T >= 1.0;
    if (totalInternalReflection)
        return {1.0, std::nullopt};

    // Refracted direction T = I / eta + (cos(theta_i) / eta - cos(theta_t)) N (§5.5,
    // "output t"), of unit length by Snell's law; normalised all the same, because for a
    // small eta it is the difference of terms of size 1 / eta and carries their rounding.
    const double cosT = std::sqrt(1.0 - sin2T);
    const glm::dvec3 transmitted = glm::normalize(incident / eta + (cosI / eta - cosT) * normal);

    // Fresnel amplitude ratios for s and p polarisation and their mean power (§5.5).
    const double rs = (cosI - eta * cosT) / (cosI + eta * cosT);
    const double rp = (eta * cosI - cosT) / (eta * cosI + cosT);
    const double kr = (rs * rs + rp * rp) / 2.0;
    return {kr, transmitted};
}

} // namespace rt::reference
