// The ball's five materials, the tables of the design document §3.2 (1) and (2), under
// the document's names. Row k is the material that key k+1 selects; each row is RGBA,
// given to glMaterialfv as it stands.
#pragma once

namespace rt::bounce {

constexpr int materialCount = 5;

// Reflectance of ambient, diffuse and specular light per channel (§3.2 (1)).
extern const float m_amb[materialCount][4];
extern const float m_diff[materialCount][4];
extern const float m_spec[materialCount][4];
// The specular exponent: the larger, the smaller and sharper the highlight (§3.2 (2)).
extern const float m_shinn[materialCount][1];

// For the window title and --help: chrome, brass, bronze, obsidian and the fifth,
// which the document leaves unnamed (cyan ambient, magenta diffuse, yellow specular).
extern const char *const materialNames[materialCount];

} // namespace rt::bounce
