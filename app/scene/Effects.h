// The effects a frame may switch off (the window's effect toggles, --effects-off): what
// each costs shows in the frame time, what each adds in the picture. "Off" means, for
// both tracers alike (docs/views.md, "Effect toggles"):
//   reflection  no ray leaves a hit: as with render.max_depth 0 (refraction goes too,
//               its rays are queued rays like the reflected ones);
//   refraction  a dielectric reflects all it hands on, as a mirror does: as with every
//               eta 0;
//   shadows     no shadow rays: every light is seen, V = 1;
//   local       no local term (ambient, diffuse, specular) and so no shadow rays: a hit
//               adds nothing of its own, transport is unchanged.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace rt {

struct Effects {
    bool reflection = true;
    bool refraction = true;
    bool shadows = true;
    bool local = true;

    bool operator==(const Effects &other) const;
    bool operator!=(const Effects &other) const { return !(*this == other); }
};

// The names of --effects-off and of the docs: "reflection", "refraction", "shadows", "local".
const std::vector<std::string> &effectNames();
// The effect of that name switched off in effects; false for an unknown name.
bool switchEffectOff(Effects &effects, const std::string &name);
// The names of the effects switched off, in effectNames() order.
std::vector<std::string> effectsOff(const Effects &effects);

} // namespace rt
