#include "shader/EffectMask.h"

namespace rt {

ShaderFeatures withEffects(ShaderFeatures features, const Effects &effects)
{
    if (!effects.reflection)
        features.transport = false;
    if (!effects.refraction || !features.transport)
        features.refraction = false;
    if (!effects.local)
        features.local = false;
    if (!effects.shadows || !features.local)
        features.shadows = false;
    if (!features.shadows)
        features.softShadows = false;
    // Without refraction a hit spawns one ray, taken before the next is spawned: one entry
    // holds the whole queue (featuresFor's rule).
    if (!features.refraction)
        features.queueSize = 1;
    return features;
}

} // namespace rt
