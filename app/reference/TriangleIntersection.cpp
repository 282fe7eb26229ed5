#include "reference/TriangleIntersection.h"

#include "reference/ErrorFreeTransforms.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <cmath>
#include <limits>

namespace rt::reference {

namespace {

// The filter's error bound, relative to the permanent (the sum of the six terms' magnitudes):
// d.(a x b) computed in double carries at most 5 roundings per term (two in a product, one
// in the cross product's difference, two in the dot product's sums), gamma_5 < 5.01 u; 8 u
// covers that and the rounding of the permanent itself. u = 2^-53 is the unit roundoff.
constexpr double filterBound = 8.0 * 0x1p-53;

// The sign of a + b + ... for doubles summed exactly: Shewchuk's Grow-Expansion (1997) keeps
// the running sum as a nonoverlapping expansion in increasing magnitude, so its sign is that
// of its last non-zero component.
template<std::size_t N> int exactSumSign(const std::array<double, N> &terms)
{
    std::array<double, N> expansion {};
    std::size_t length = 0;
    for (const double term : terms) {
        double carry = term;
        for (std::size_t i = 0; i < length; ++i) {
            const Split sum = twoSum(carry, expansion[i]);
            expansion[i] = sum.error;
            carry = sum.value;
        }
        expansion[length++] = carry;
    }
    for (std::size_t i = length; i-- > 0;) {
        if (expansion[i] != 0.0)
            return expansion[i] > 0.0 ? 1 : -1;
    }
    return 0;
}

// The exact sign of det(a, b, d) = d.(a x b): its six triple products, each exactly four
// doubles (TwoProduct of p q, then of both parts with r), summed exactly.
int exactDeterminantSign(const glm::dvec3 &a, const glm::dvec3 &b, const glm::dvec3 &d)
{
    const double products[6][3] = {
        {a.y, b.z, d.x},
        {-a.z, b.y, d.x},
        {a.z, b.x, d.y},
        {-a.x, b.z, d.y},
        {a.x, b.y, d.z},
        {-a.y, b.x, d.z},
    };
    std::array<double, 24> terms {};
    for (std::size_t k = 0; k < 6; ++k) {
        const Split pq = twoProduct(products[k][0], products[k][1]);
        const Split high = twoProduct(pq.value, products[k][2]);
        const Split low = twoProduct(pq.error, products[k][2]);
        terms[4 * k] = high.value;
        terms[4 * k + 1] = high.error;
        terms[4 * k + 2] = low.value;
        terms[4 * k + 3] = low.error;
    }
    return exactSumSign(terms);
}

// An edge function: its value in double and its exact sign. Where they disagree (the value
// within rounding of 0) the value is taken as 0, so that the barycentric coordinates
// computed from the values keep the exact signs.
struct EdgeFunction {
    double value;
    int sign;
};

EdgeFunction edgeFunction(const glm::dvec3 &a, const glm::dvec3 &b, const glm::dvec3 &d)
{
    const double value = glm::dot(d, glm::cross(a, b));
    const glm::dvec3 absA = glm::abs(a), absB = glm::abs(b), absD = glm::abs(d);
    const double permanent = absD.x * (absA.y * absB.z + absA.z * absB.y) + absD.y * (absA.z * absB.x + absA.x * absB.z)
        + absD.z * (absA.x * absB.y + absA.y * absB.x);
    if (std::abs(value) > filterBound * permanent)
        return {value, value > 0.0 ? 1 : -1};
    const int sign = exactDeterminantSign(a, b, d);
    const bool valueAgrees = (value > 0.0 && sign > 0) || (value < 0.0 && sign < 0);
    return {valueAgrees ? value : 0.0, sign};
}

// Whether two edge signs leave room for one side: not one positive and one negative.
bool compatible(int first, int second)
{
    return first * second >= 0;
}

} // namespace

std::optional<TriangleHit> intersectTriangle(const Ray &ray, const std::array<glm::dvec3, 3> &vertices)
{
    // Vertices relative to the ray's origin, rounded once each.
    const glm::dvec3 a0 = vertices[0] - ray.origin;
    const glm::dvec3 a1 = vertices[1] - ray.origin;
    const glm::dvec3 a2 = vertices[2] - ray.origin;
    const glm::dvec3 &d = ray.direction;

    // Edge tests: the line is inside where no two exact signs are opposite (a zero, on the
    // edge's plane through O, goes with either side).
    const EdgeFunction e0 = edgeFunction(a1, a2, d);
    const EdgeFunction e1 = edgeFunction(a2, a0, d);
    if (!compatible(e0.sign, e1.sign))
        return std::nullopt;
    const EdgeFunction e2 = edgeFunction(a0, a1, d);
    if (!compatible(e0.sign, e2.sign) || !compatible(e1.sign, e2.sign))
        return std::nullopt;
    // All three zero: the line lies in the triangle's plane (or the triangle has no area).
    const double sum = e0.value + e1.value + e2.value;
    if (sum == 0.0)
        return std::nullopt;

    // Distance to the triangle's plane, as for a plane (PlaneIntersection, §5.4).
    const glm::dvec3 normal = glm::cross(vertices[1] - vertices[0], vertices[2] - vertices[0]);
    const double denominator = glm::dot(normal, d);
    const double t = glm::dot(normal, a0) / denominator;
    // Written as "in front" so that 0 / 0 and a nearly parallel ray's overflow are misses.
    const bool inFront = std::isfinite(t) && t > 0.0;
    if (!inFront)
        return std::nullopt;
    return TriangleHit {t, glm::dvec3(e0.value, e1.value, e2.value) / sum};
}

} // namespace rt::reference
