#include "Materials.h"

namespace rt::bounce {

// Copied digit for digit from the design document §3.2 (1), (2).
const float m_amb[materialCount][4] = {{0.250000f, 0.250000f, 0.250000f, 1.0f}, // chrome
    {0.329412f, 0.223529f, 0.027451f, 1.0f}, // brass
    {0.212500f, 0.127500f, 0.054000f, 1.0f}, // bronze
    {0.053750f, 0.050000f, 0.066250f, 1.0f}, // obsidian
    {0.0f, 1.0f, 1.0f, 1.0f}};

const float m_diff[materialCount][4]
    = {{0.400000f, 0.400000f, 0.400000f, 1.0f}, {0.780392f, 0.568627f, 0.113725f, 1.0f},
        {0.714000f, 0.428400f, 0.181440f, 1.0f}, {0.182759f, 0.170000f, 0.225250f, 1.0f}, {1.0f, 0.0f, 1.0f, 0.6f}};

const float m_spec[materialCount][4]
    = {{0.774597f, 0.774597f, 0.774597f, 1.0f}, {0.992157f, 0.941176f, 0.807843f, 1.0f},
        {0.393548f, 0.271906f, 0.166721f, 1.0f}, {0.332741f, 0.328634f, 0.346435f, 1.0f}, {1.0f, 1.0f, 0.0f, 1.0f}};

const float m_shinn[materialCount][1] = {{76.800003f}, {27.8974f}, {55.6f}, {38.4f}, {100.0f}};

const char *const materialNames[materialCount] = {"chrome", "brass", "bronze", "obsidian", "cyan-magenta-yellow"};

} // namespace rt::bounce
