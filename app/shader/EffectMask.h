// The effect toggles (scene/Effects.h) as the shader's specialisation: an effect switched
// off is compiled out, exactly as for a scene that never called for it, so the frame time
// shows what the effect costs and the image is the CPU reference's with that effect off.
#pragma once

#include "scene/Effects.h"
#include "shader/ShaderFeatures.h"

namespace rt {

// features less what effects switches off: reflection takes the ray queue (and refraction
// with it, FEATURE_TRANSPORT), refraction FEATURE_REFRACTION (a dielectric then reflects as
// a mirror), shadows the shadow rays, local the local term (and its shadow rays).
ShaderFeatures withEffects(ShaderFeatures features, const Effects &effects);

} // namespace rt
