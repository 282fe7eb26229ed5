// Seeded value noise: the only source of irregularity in the generated images, so
// every run gives the same pixels.
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>

namespace rt::skygen {

// A pseudo-random value in [0, 1) for lattice point p under `seed`: an integer hash,
// no global state.
double latticeValue(const glm::ivec3 &p, std::uint32_t seed);

// Value noise in [0, 1): lattice values blended with the quintic fade 6t^5 - 15t^4 + 10t^3,
// smooth (C2) everywhere.
double valueNoise(const glm::dvec3 &p, std::uint32_t seed);

// Fractal sum of `octaves` layers of valueNoise, each at twice the frequency and half
// the weight of the one before, normalised back to [0, 1).
double fbm(const glm::dvec3 &p, int octaves, std::uint32_t seed);

} // namespace rt::skygen
