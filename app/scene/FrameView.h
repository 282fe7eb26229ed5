// What a frame shows: the shaded image, or one of the teaching views of docs/views.md.
//
// Both tracers produce the same raw data for a view (glsl.frag under VIEW_* defines, the
// CPU reference's renderReferenceView), so a view is checked like an image: pixel by pixel.
#pragma once

#include <optional>
#include <string>

namespace rt {

enum class FrameView {
    Shaded, // the picture
    Heatmap, // per pixel: R queue rays traced (primary, reflected, refracted), G shadow rays, B their sum
    Normals, // the outward (shading) normal at the pixel centre's first hit, raw in [-1, 1]; (0, 0, 0) on a miss
    Depth, // the distance along the pixel centre's unit primary ray to its first hit; 0 on a miss
    ObjectId, // 1 + the hit object's index (spheres, planes, boxes, then meshes, in file order); 0 on a miss
};

// The names of --view and of the docs: "shaded", "heatmap", "normals", "depth", "id".
std::string frameViewName(FrameView view);
std::optional<FrameView> frameViewFromName(const std::string &name);

} // namespace rt
