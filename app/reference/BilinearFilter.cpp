#include "reference/BilinearFilter.h"

#include <algorithm>
#include <cmath>

namespace rt::reference {

namespace {

int wrapIndex(long long index, int size, TexelWrap wrap)
{
    if (wrap == TexelWrap::ClampToEdge)
        return static_cast<int>(std::clamp<long long>(index, 0, size - 1));
    const long long m = index % size;
    return static_cast<int>(m < 0 ? m + size : m);
}

glm::dvec3 texel(const Image &image, int column, int row)
{
    const glm::vec3 c = image.at(column, row);
    return {c.r, c.g, c.b};
}

} // namespace

glm::dvec3 bilinearTexel(const Image &image, double x, double y, TexelWrap wrap)
{
    // Upper-left texel of the 2x2 footprint and the weights toward the other three: texel
    // centres sit at half-integers, so the footprint starts at floor(x - 0.5).
    const double fx = x - 0.5, fy = y - 0.5;
    const double cx = std::floor(fx), cy = std::floor(fy);
    const double wx = fx - cx, wy = fy - cy;
    const int c0 = wrapIndex(static_cast<long long>(cx), image.width, wrap);
    const int c1 = wrapIndex(static_cast<long long>(cx) + 1, image.width, wrap);
    const int r0 = wrapIndex(static_cast<long long>(cy), image.height, wrap);
    const int r1 = wrapIndex(static_cast<long long>(cy) + 1, image.height, wrap);

    // Blend along x on both rows, then along y.
    const glm::dvec3 top = (1.0 - wx) * texel(image, c0, r0) + wx * texel(image, c1, r0);
    const glm::dvec3 bottom = (1.0 - wx) * texel(image, c0, r1) + wx * texel(image, c1, r1);
    return (1.0 - wy) * top + wy * bottom;
}

} // namespace rt::reference
