// A validated Scene as POV-Ray 3.7 scene description language, so that POV-Ray can be
// timed on the same scene as the tracer (`raytrace --bench --scaling`).
//
// As close as the two formats allow:
// - camera: the contract's pinhole (vertical fov_y) as POV-Ray's horizontal `angle` with
//   `right -x*W/H`, which keeps the scene's right-handed coordinates as they are;
// - lights: point lights; an area light (radius > 0) as a circular area_light with about
//   `samples` rays;
// - materials: the local term's share phong_factor as diffuse, the specular colour's mean
//   as Blinn `specular` with roughness 1/shininess (POV-Ray's highlight is the same
//   (N·H)^shininess), the ambient colour through ambient_light = the scene's ambient;
//   a mirror (eta 0) as `reflection` 1 − phong_factor; a dielectric as a transmitting
//   pigment with `interior { ior eta }` and Fresnel reflection under conserve_energy;
// - objects: spheres, boxes (a transformed one under POV-Ray's matrix), bounded planes as
//   unit polygons under a matrix that maps (u, v) to point + u·width + v·height, so a
//   texture's image_map lands where the contract's (u, v) puts it (repeating, bilinear),
//   and each mesh as a mesh2 of its triangles in world coordinates (vertex_vectors,
//   normal_vectors, uv_vectors with uv_mapping, face_indices; corners shared where they
//   are equal);
// - skybox: six emitting polygons with the face images, far around the camera, oriented
//   by OpenGL's table 8.19 as the tracers read them;
// - depth: max_trace_level = max_depth + 1 (POV-Ray counts the primary ray as level 1),
//   adc_bailout = min_power; images are read and written linear (gamma 1).
// What differs: POV-Ray lets light through glass to the surfaces behind (the contract:
// every object blocks shadow rays), a texture's colour is also multiplied into the
// ambient term, and textures on spheres use POV-Ray's spherical map, whose seam is not
// where the contract puts it.
#pragma once

#include "image/Image.h"
#include "scene/Scene.h"

#include <string>
#include <vector>

namespace rt {

struct PovRayScene {
    std::string sdl; // the .pov file's text
    struct ImageFile {
        std::string fileName; // beside the .pov, as the SDL names it
        const Image *image = nullptr; // into the exported Scene, which must outlive this
    };
    std::vector<ImageFile> images;
};

// The scene rendered at width x height (the aspect ratio is part of POV-Ray's camera).
PovRayScene povRayScene(const Scene &scene, int width, int height);

// Writes dir/name.pov and its images (PNG, through writeImage) into dir and returns the
// .pov's path. Throws std::runtime_error naming a file that cannot be written.
std::string writePovRayScene(const PovRayScene &pov, const std::string &dir, const std::string &name);

} // namespace rt
