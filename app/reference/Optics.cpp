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

    // Snell's law: sin(theta_t) = sin(theta_i) / eta (§5.5 eq. 1), so
    // cos^2(theta_t) = 1 - sin^2(theta_i) / eta^2, in the form without cancellation for each
    // range of eta (as optics.glsl; tests/test_shader_numerics.cpp): for eta >= 1, with
    // s = 1 / eta, (1 - s)(1 + s) + (s cos i)^2, non-negative terms, exact at eta = 1; for
    // eta < 1, 1 - |T_t|^2 with T_t = (I + cos(theta_i) N) / eta the refracted ray's tangential
    // part (length sin(theta_t)), which keeps the digits of sin(theta_i) near normal incidence,
    // where those of 1 - cos^2(theta_i) are lost to the rounding of cos(theta_i) (magnified by
    // 2 / eta^2), and is scaled before it is squared, so a tiny angle does not underflow.
    const double s = 1.0 / eta;
    const glm::dvec3 tangentialT = eta >= 1.0 ? glm::dvec3(0.0) : (incident + cosI * normal) / eta;
    const double cos2T
        = eta >= 1.0 ? (1.0 - s) * (1.0 + s) + (s * cosI) * (s * cosI) : 1.0 - glm::dot(tangentialT, tangentialT);

    // Total internal reflection: no angle theta_t has that sine, everything is reflected.
    // The critical angle itself (cos(theta_t) = 0) has rs = rp = 1 and belongs here too,
    // which also keeps a grazing ray at eta = 1 out of rs = 0 / 0 below.
    const bool totalInternalReflection = cos2T <= 0.0;
    if (totalInternalReflection)
        return {1.0, std::nullopt};

    // Refracted direction T = I / eta + (cos(theta_i) / eta - cos(theta_t)) N (§5.5,
    // "output t"), of unit length by Snell's law; normalised all the same, because for a
    // small eta it is the difference of terms of size 1 / eta and carries their rounding.
    // For eta < 1 grouped as T_t - cos(theta_t) N: the document's order cancels those terms
    // in the normal part, to 0 (and a NaN) at normal incidence for a tiny eta.
    const double cosT = std::sqrt(cos2T);
    const glm::dvec3 transmitted = eta >= 1.0 ? glm::normalize(incident / eta + (cosI / eta - cosT) * normal)
                                              : glm::normalize(tangentialT - cosT * normal);

    // Fresnel amplitude ratios for s and p polarisation and their mean power (§5.5).
    const double rs = (cosI - eta * cosT) / (cosI + eta * cosT);
    const double rp = (eta * cosI - cosT) / (eta * cosI + cosT);
    const double kr = (rs * rs + rp * rp) / 2.0;
    return {kr, transmitted};
}

} // namespace rt::reference
