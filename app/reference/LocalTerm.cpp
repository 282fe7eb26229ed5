#include "reference/LocalTerm.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace rt::reference {

glm::dvec3 localTerm(
    const Material &material, const ShadingPoint &point, const Scene &scene, const LightVisibility &visibility)
{
    // Ambient: the material's ambient colour lit by the scene's, never shadowed.
    glm::dvec3 sum = material.ambient * scene.ambient;

    for (const Light &light : scene.lights) {
        // Lights behind the surface add nothing; written as "faces the light" so that a
        // degenerate L (a light at the point itself) counts as behind, not as NaN.
        const glm::dvec3 toLight = glm::normalize(light.position - point.position);
        const double nDotL = glm::dot(point.normal, toLight);
        const bool facesLight = nDotL > 0.0;
        if (!facesLight)
            continue;

        // Diffuse and specular with the half vector H = normalize(L - D) (§5.6).
        const glm::dvec3 halfVector = glm::normalize(toLight - point.rayDirection);
        const double nDotH = std::max(0.0, glm::dot(point.normal, halfVector));
        const glm::dvec3 lit = point.diffuse * nDotL + material.specular * std::pow(nDotH, material.shininess);

        sum += visibility(light) * light.color * lit;
    }
    return sum;
}

} // namespace rt::reference
