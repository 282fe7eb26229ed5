// The teaching view a frame shows (scene/FrameView.h), as the define glsl.frag compiles
// it in with: VIEW_HEATMAP, VIEW_NORMALS, VIEW_DEPTH or VIEW_OBJECT_ID; none for the
// shaded picture, whose program stays exactly what ShaderFeatures says.
#pragma once

#include "scene/FrameView.h"

#include <string>

namespace rt {

// The preprocessor line(s) that go after ShaderFeatures::defines().
std::string viewDefines(FrameView view);

} // namespace rt
