// Error-free transformations of floating-point arithmetic: a rounded result together with
// its exact rounding error, the building blocks of the compensated and exact computations
// in SphereIntersection (c = |f|^2 - R^2) and TriangleIntersection (exact edge signs).
// They need round-to-nearest and no reassociation (no -ffast-math).
#pragma once

#include <cmath>

namespace rt::reference {

// A rounded result and its rounding error: value + error is exact.
struct Split {
    double value;
    double error;
};

// Dekker's TwoProduct, exact with a fused multiply-add (barring underflow).
inline Split twoProduct(double a, double b)
{
    const double product = a * b;
    return {product, std::fma(a, b, -product)};
}

// Knuth's TwoSum, exact for any two doubles (barring overflow).
inline Split twoSum(double a, double b)
{
    const double sum = a + b;
    const double bPart = sum - a;
    return {sum, (a - (sum - bPart)) + (b - bPart)};
}

} // namespace rt::reference
