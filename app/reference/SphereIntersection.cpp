#include "reference/SphereIntersection.h"

#include "reference/ErrorFreeTransforms.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <utility>

namespace rt::reference {

namespace {

// c = |f|^2 - R^2 as if computed in twice the precision (Ogita, Rump and Oishi 2005, "Dot2";
// pbrt-v4's InnerProduct). For an origin near a large sphere, |f|^2 ~ R^2 and the plain
// difference keeps only the digits of |f|^2 beyond R^2: from 1.5 above a ground of radius
// 1e4 that is 12 of 16, and the near root c / q below would inherit the loss.
double offsetFromSurface(const glm::dvec3 &f, double radius)
{
    const Split terms[4]
        = {twoProduct(f.x, f.x), twoProduct(f.y, f.y), twoProduct(f.z, f.z), twoProduct(radius, -radius)};
    double sum = terms[0].value;
    double correction = terms[0].error;
    for (int i = 1; i < 4; ++i) {
        const Split partial = twoSum(sum, terms[i].value);
        sum = partial.value;
        correction += partial.error + terms[i].error;
    }
    return sum + correction;
}

} // namespace

std::optional<SphereRoots> sphereRoots(const Ray &ray, const glm::dvec3 &center, double radius)
{
    // Compute the quadratic's coefficients (§5.3) with the sphere's centre as origin.
    const glm::dvec3 f = ray.origin - center;
    const glm::dvec3 &d = ray.direction;
    const double a = glm::dot(d, d);
    const double b = 2.0 * glm::dot(d, f);
    const double c = offsetFromSurface(f, radius);

    // Compute the discriminant as 4a (R + |v|)(R - |v|), v the centre's perpendicular to
    // the line (pbrt-v4, Sphere::BasicIntersect): for a small or distant sphere b^2 - 4ac is
    // the difference of two nearly equal numbers (both ~ 4a|f|^2, with R^2 << |f|^2) and
    // keeps only the digits they have beyond 4aR^2, while |v| is found without cancellation.
    const glm::dvec3 v = f - (b / (2.0 * a)) * d;
    const double distanceToLine = glm::length(v);
    const double discriminant = 4.0 * a * (radius + distanceToLine) * (radius - distanceToLine);
    if (discriminant < 0.0)
        return std::nullopt;

    // Compute the roots as q / a and c / q with q = -(b + sign(b) sqrt(discriminant)) / 2:
    // q adds two numbers of one sign, so the root the textbook form gets as the small
    // difference -b -+ sqrt(discriminant) (the near hit from just above a large sphere,
    // where c is small and sqrt(discriminant) ~ |b|) comes from c / q instead, and both
    // roots keep full relative precision.
    const double rootDiscriminant = std::sqrt(discriminant);
    const double q = b < 0.0 ? -0.5 * (b - rootDiscriminant) : -0.5 * (b + rootDiscriminant);
    double t0 = q / a;
    // q = 0 only when b = 0 and the ray's line touches the sphere at its foot point:
    // both roots are then 0 (c = 0), which c / q would give as 0 / 0.
    double t1 = q != 0.0 ? c / q : t0;
    if (t0 > t1)
        std::swap(t0, t1);
    return SphereRoots {t0, t1};
}

std::optional<double> intersectSphere(const Ray &ray, const glm::dvec3 &center, double radius)
{
    // Keep the nearest root in front of the origin: t0 from outside, t1 from inside (§5.3).
    const std::optional<SphereRoots> roots = sphereRoots(ray, center, radius);
    if (!roots)
        return std::nullopt;
    if (roots->t0 > 0.0)
        return roots->t0;
    if (roots->t1 > 0.0)
        return roots->t1;
    return std::nullopt;
}

} // namespace rt::reference
