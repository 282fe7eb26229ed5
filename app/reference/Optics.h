// Reflection and refraction at a surface (design document §5.5).
//
// eta is the relative index n_T / n_I of the side the ray goes into over the side it comes
// from; Snell's law sin(theta_i) = eta sin(theta_t). The unpolarised Fresnel reflectance is
// kr = (rs^2 + rp^2) / 2 and the transmitted share 1 - kr.
#pragma once

#include <glm/vec3.hpp>

#include <optional>

namespace rt::reference {

// Mirror direction of unit `incident` about unit `normal` (either orientation).
glm::dvec3 reflect(const glm::dvec3 &incident, const glm::dvec3 &normal);

struct Refraction {
    double kr = 1.0; // Fresnel reflectance in [0, 1]
    std::optional<glm::dvec3> transmitted; // unit; none under total internal reflection
};

// Fresnel reflectance and refracted direction for unit `incident` meeting a surface whose
// unit `normal` is turned against it (normal . incident <= 0), relative index eta > 0. A
// normal that faces away (a triangle's bent shading normal can) counts as grazing:
// cos(theta_i) is clamped to 0, and kr = 1.
Refraction refraction(const glm::dvec3 &incident, const glm::dvec3 &normal, double eta);

} // namespace rt::reference
