#include "generator/Noise.h"

#include <cmath>

namespace rt::skygen {

namespace {

// Chris Wellons' "lowbias32" integer hash: cheap, with good avalanche, so lattice
// values show no visible pattern.
std::uint32_t hash32(std::uint32_t x)
{
    x ^= x >> 16;
    x *= 0x7feb352dU;
    x ^= x >> 15;
    x *= 0x846ca68bU;
    x ^= x >> 16;
    return x;
}

std::uint32_t seedHash(std::uint32_t seed)
{
    return hash32(seed ^ 0x9e3779b9U);
}

// One lattice coordinate folded into a running hash.
std::uint32_t hashStep(std::uint32_t h, int coordinate)
{
    return hash32(h ^ static_cast<std::uint32_t>(coordinate));
}

// The top 24 bits as a double in [0, 1), exactly.
double toUnit(std::uint32_t h)
{
    return (h >> 8) * (1.0 / 16777216.0);
}

double fade(double t)
{
    return t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
}

double mix(double a, double b, double t)
{
    return a + (b - a) * t;
}

} // namespace

double latticeValue(const glm::ivec3 &p, std::uint32_t seed)
{
    return toUnit(hashStep(hashStep(hashStep(seedHash(seed), p.x), p.y), p.z));
}

double valueNoise(const glm::dvec3 &p, std::uint32_t seed)
{
    const glm::dvec3 cell(std::floor(p.x), std::floor(p.y), std::floor(p.z));
    const glm::ivec3 i(cell);
    const glm::dvec3 f = p - cell;
    const double u = fade(f.x), v = fade(f.y), w = fade(f.z);
    // The same values as latticeValue at the cell's eight corners, sharing the hash
    // prefixes: 14 hashes instead of 32.
    const std::uint32_t h = seedHash(seed);
    const std::uint32_t hx[2] = {hashStep(h, i.x), hashStep(h, i.x + 1)};
    double corner[2][2][2];
    for (int a = 0; a < 2; ++a) {
        for (int b = 0; b < 2; ++b) {
            const std::uint32_t hxy = hashStep(hx[a], i.y + b);
            corner[a][b][0] = toUnit(hashStep(hxy, i.z));
            corner[a][b][1] = toUnit(hashStep(hxy, i.z + 1));
        }
    }
    const double x00 = mix(corner[0][0][0], corner[1][0][0], u);
    const double x10 = mix(corner[0][1][0], corner[1][1][0], u);
    const double x01 = mix(corner[0][0][1], corner[1][0][1], u);
    const double x11 = mix(corner[0][1][1], corner[1][1][1], u);
    return mix(mix(x00, x10, v), mix(x01, x11, v), w);
}

double fbm(const glm::dvec3 &p, int octaves, std::uint32_t seed)
{
    double sum = 0.0, weight = 1.0, total = 0.0;
    glm::dvec3 q = p;
    for (int octave = 0; octave < octaves; ++octave) {
        sum += weight * valueNoise(q, seed + static_cast<std::uint32_t>(octave));
        total += weight;
        weight *= 0.5;
        // Shift each octave off the lattice of the one before, so lattice lines do not
        // line up into visible creases.
        q = q * 2.0 + glm::dvec3(17.31, 5.77, 11.13);
    }
    return sum / total;
}

} // namespace rt::skygen
