// The scene as glsl.frag reads it: the uniform blocks app/gl/SceneBuffers.cpp writes
// (their std140 layouts pinned by static_asserts there), the camera and render
// settings, and one accessor per object kind.

// The scene lives in uniform blocks (std140; every member a vec4, so std140 and the
// host's packing agree), read at loop indices known at compile time (llvmpipe's rules). The
// capacities are the loader's limits (app/scene/Scene.h) and fit the 64 KiB a block may hold.
struct GpuMaterial {
    vec4 ambient_phong;        // xyz ambient, w phong_factor
    vec4 diffuse_eta;          // xyz diffuse, w eta
    vec4 specular_shininess;   // xyz specular, w shininess
    ivec4 texture_index;       // x texture (-1 none)
};
struct GpuSphere {
    vec4 center_radius;
    vec4 anchor;               // xyz: the surface point nearest the camera (struct sphere)
    ivec4 material_index;
};
struct GpuPlane {
    vec4 point_material;       // w: material index (exact as a float below 2^24)
    vec4 width;
    vec4 height;
    vec4 normal;
};
struct GpuBox {
    vec4 min_material;         // w: material index (exact as a float)
    vec4 max;
};
struct GpuLight {
    vec4 position_radius;
    vec4 color_samples;        // w: shadow samples (exact as a float)
};
struct GpuTexture {
    ivec4 offset_size;         // x first texel in texels[], y width, z height
};

// Each block's binding point is set by the host (app/gl/RayRenderer, glUniformBlockBinding),
// as OpenGL 4.1 has no layout(binding = ...).
layout(std140) uniform Materials { GpuMaterial materials[MATERIAL_CAPACITY]; };
layout(std140) uniform Spheres { GpuSphere spheres[SPHERE_CAPACITY]; };
layout(std140) uniform Planes { GpuPlane planes[PLANE_CAPACITY]; };
layout(std140) uniform Boxes { GpuBox boxes[BOX_CAPACITY]; };
layout(std140) uniform Lights { GpuLight lights[LIGHT_CAPACITY]; };
layout(std140) uniform Textures { GpuTexture textures[TEXTURE_CAPACITY]; };
// The skybox's six faces in texels (GL_TEXTURE_CUBE_MAP_POSITIVE_X + i order, each
// side x side, top row first): x the first texel of face 0, y the side.
uniform ivec2 sky_faces;

uniform vec2 image_size;       // the image in pixels (the camera's W x H)
uniform vec3 camera_right;     // R, U, F of the contract's pinhole camera, scaled:
uniform vec3 camera_up;        // right by aspect * tan(fov/2), up by tan(fov/2)
uniform vec3 camera_forward;
// Object counts: compile-time constants in a specialised shader (the loops unroll and
// every scene read becomes a scalar load), uniforms in the full one.
#ifndef SPHERE_COUNT
uniform int sphere_count;
#define SPHERE_COUNT sphere_count
#endif
#ifndef PLANE_COUNT
uniform int plane_count;
#define PLANE_COUNT plane_count
#endif
#ifndef BOX_COUNT
uniform int box_count;
#define BOX_COUNT box_count
#endif
#ifndef LIGHT_COUNT
uniform int light_count;
#define LIGHT_COUNT light_count
#endif
uniform vec3 scene_ambient;
uniform int max_depth;
uniform float min_power;
uniform int samples_per_pixel;
uniform int sample_first;      // this draw's samples of the pixel (loop_budget.glsl)
uniform int sample_count;
uniform int pass_index;        // progressive passes (the window): 0 is the plain image

// Pass k > 0 shifts every sample pattern by the k-th point of the R2 sequence
// (Roberts 2018, golden ratios of dimension 2), so the mean over passes converges;
// pass 0 shifts nothing and gives exactly the documented patterns.
vec2 pass_shift()
{
    return fract(float(pass_index) * vec2(0.7548776662466927, 0.5698402909980532));
}


material material_at(int index)
{
    GpuMaterial m = materials[index];
    return material(m.ambient_phong.w, m.ambient_phong.xyz, m.diffuse_eta.xyz, m.specular_shininess.xyz,
                    m.specular_shininess.w, m.diffuse_eta.w, m.texture_index.x);
}

sphere sphere_at(int index)
{
    GpuSphere s = spheres[index];
    return sphere(s.center_radius.xyz, s.center_radius.w, s.material_index.x, s.anchor.xyz);
}

plane plane_at(int index)
{
    GpuPlane p = planes[index];
    return plane(p.point_material.xyz, p.normal.xyz, p.width.xyz, p.height.xyz, int(p.point_material.w));
}
