// glsl.frag: the per-pixel ray tracer of the design document (sections 4.2.1, 5.7).
//
// Each fragment traces its pixel's rays breadth-first through a circular queue of
// QMAX entries (no recursion, which GLSL forbids): a ray that meets nothing gains the
// pixel its power times the skybox; at a hit, the local Phong term (section 5.6) with
// shadow rays is added, and a mirror or dielectric spawns reflected and refracted rays
// (section 5.5). The rules are those of docs/scene-format.md and
// docs/tracing-conventions.md; the CPU reference (app/reference) follows the same.
//
// The host (app/shader/ShaderSource) puts `#version`, then one #define per effect the
// scene calls for (app/shader/ShaderFeatures), then QMAX, before this text, and expands
// the #include lines. An effect not defined is compiled out.
//   FEATURE_SPHERES FEATURE_PLANES FEATURE_BOXES   geometry present
//   FEATURE_LOCAL          some material has phong_factor > 0
//   FEATURE_SHADOWS        ... and there are lights: shadow rays
//   FEATURE_SOFT_SHADOWS   some light has a radius > 0
//   FEATURE_TRANSPORT      some material has phong_factor < 1: the ray queue
//   FEATURE_REFRACTION     some such material has eta > 0
//   FEATURE_TEXTURES       some object's material has a texture; FEATURE_SPHERE_TEXTURES,
//                          FEATURE_PLANE_TEXTURES, FEATURE_BOX_TEXTURES: on which kind
//   FEATURE_SKYBOX         a skybox, else black
//   FEATURE_SUPERSAMPLING  samples_per_pixel > 1
//   SHADING_PHONG          render.shading "phong": local term of the first hit only

#include "geometry.glsl"
#include "optics.glsl"
#include "texels.glsl"

// This shader is written for how llvmpipe runs it, stated once, with the measurements, in
// docs/performance.md, "How llvmpipe runs this shader" ("llvmpipe's rules" below): both
// sides of every `if` run; a loop's body runs at least once; a uniform read at a
// compile-time index is one load, at a per-lane index a gather. So what a scene does not
// use is compiled out (app/shader/ShaderFeatures) rather than branched around.

// --- Scene buffers (layout written by app/gl/SceneBuffers.cpp) ---------------------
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

layout(std140, binding = 0) uniform Materials { GpuMaterial materials[MATERIAL_CAPACITY]; };
layout(std140, binding = 1) uniform Spheres { GpuSphere spheres[SPHERE_CAPACITY]; };
layout(std140, binding = 2) uniform Planes { GpuPlane planes[PLANE_CAPACITY]; };
layout(std140, binding = 3) uniform Boxes { GpuBox boxes[BOX_CAPACITY]; };
layout(std140, binding = 4) uniform Lights { GpuLight lights[LIGHT_CAPACITY]; };
layout(std140, binding = 5) uniform Textures { GpuTexture textures[TEXTURE_CAPACITY]; };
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
uniform int pass_index;        // progressive passes (the window): 0 is the plain image

// Pass k > 0 shifts every sample pattern by the k-th point of the R2 sequence
// (Roberts 2018, golden ratios of dimension 2), so the mean over passes converges;
// pass 0 shifts nothing and gives exactly the documented patterns.
vec2 pass_shift()
{
    return fract(float(pass_index) * vec2(0.7548776662466927, 0.5698402909980532));
}

out vec4 frag_color;

material material_at(int index)
{
    GpuMaterial m = materials[index];
    return material(m.ambient_phong.w, m.ambient_phong.xyz, m.diffuse_eta.xyz, m.specular_shininess.xyz,
                    m.specular_shininess.w, m.diffuse_eta.w, m.texture_index.x);
}

sphere sphere_at(int index)
{
    GpuSphere s = spheres[index];
    return sphere(s.center_radius.xyz, s.center_radius.w, s.material_index.x);
}

plane plane_at(int index)
{
    GpuPlane p = planes[index];
    return plane(p.point_material.xyz, p.normal.xyz, p.width.xyz, p.height.xyz, int(p.point_material.w));
}

#ifdef FEATURE_BOXES
vec3 box_face_normal(int face)
{
    vec3 n = vec3(0.0);
    n[face / 2] = (face % 2 == 1) ? 1.0 : -1.0;
    return n;
}

// (u, v) over the face's width and height as boxFaces spans them.
vec2 box_face_uv(in GpuBox b, int face, in vec3 hit)
{
    vec3 rel = (hit - b.min_material.xyz) / (b.max.xyz - b.min_material.xyz);
    if (face == 0) return rel.zy;
    if (face == 1) return rel.yz;
    if (face == 2) return rel.xz;
    if (face == 3) return rel.zx;
    if (face == 4) return rel.yx;
    return rel.xy;
}
#endif

#ifdef FEATURE_TEXTURES
// Texture `index` of the scene's table at (u, v) (texels.glsl); a miss reports -1.
texel_lookup texture_lookup(int index, vec2 uv)
{
    return texture_texels(textures[max(index, 0)].offset_size, uv);
}

const float PI = 3.14159265358979;

vec2 sphere_uv(in vec3 n)
{
    return vec2(0.5 + atan(n.x, n.z) / (2.0 * PI), 0.5 + asin(clamp(n.y, -1.0, 1.0)) / PI);
}
#endif

// The design document's next_intersection: the nearest surface along the ray. On a hit,
// origin becomes the hit point, normal the surface's outward geometric normal, mat its
// material, uv the texture coordinates where mat has a texture (the caller fetches
// it: see next_surface) and min_offset the least offset a ray leaving it takes.
bool next_intersection(
    inout vec3 origin, in vec3 direction, out vec3 normal, out material mat, out vec2 uv, out float min_offset)
{
    // The nearest surface's data are copied as the loops find it, at indices known at
    // compile time; read after the loops at the hit's index, each would be a gather
    // (llvmpipe's rules).
    float nearest = 1.0 / 0.0;
    int hit_kind = 0; // 0 nothing, 1 sphere, 2 plane, 3 box
    int material_index = 0;
    float dist;
    uv = vec2(0.0);
    min_offset = 0.0;
#ifdef FEATURE_SPHERES
    sphere hit_sphere = sphere_at(0);
    for (int i = 0; i < SPHERE_COUNT; ++i) {
        sphere s = sphere_at(i);
        if (line_sphere_intersection(origin, direction, s, dist) && dist < nearest) {
            nearest = dist;
            hit_kind = 1;
            hit_sphere = s;
        }
    }
#endif
#ifdef FEATURE_PLANES
    plane hit_plane = plane_at(0);
    for (int i = 0; i < PLANE_COUNT; ++i) {
        plane p = plane_at(i);
        if (line_plane_intersection(origin, direction, p, dist) && dist < nearest) {
            nearest = dist;
            hit_kind = 2;
            hit_plane = p;
        }
    }
#endif
#ifdef FEATURE_BOXES
    GpuBox hit_box = boxes[0];
    int hit_face = 0;
    vec3 inv_direction = slab_inverse(direction);
    for (int b = 0; b < BOX_COUNT; ++b) {
        int face;
        if (line_box_intersection(origin, inv_direction, boxes[b].min_material.xyz, boxes[b].max.xyz, dist, face)
            && dist < nearest) {
            nearest = dist;
            hit_kind = 3;
            hit_box = boxes[b];
            hit_face = face;
        }
    }
#endif
    if (hit_kind == 0) {
        normal = vec3(0.0);
        mat = material_at(0);
        return false;
    }
    vec3 hit = origin + nearest * direction;
#ifdef FEATURE_SPHERES
    if (hit_kind == 1) {
        normal = normalize(hit - hit_sphere.center);
        // Re-project onto the surface: the hit point's rounding error is then that of the
        // centre and radius, not of the (possibly long) ray.
        hit = hit_sphere.center + hit_sphere.radius * normal;
        material_index = hit_sphere.mat;
        min_offset = SPHERE_OFFSET_RELATIVE * hit_sphere.radius;
    }
#endif
#ifdef FEATURE_PLANES
    if (hit_kind == 2) {
        normal = hit_plane.normal;
        material_index = hit_plane.mat;
    }
#endif
#ifdef FEATURE_BOXES
    if (hit_kind == 3) {
        normal = box_face_normal(hit_face);
        material_index = int(hit_box.min_material.w);
    }
#endif
    // One material read for whichever surface was hit (a gather: llvmpipe's rules).
    mat = material_at(material_index);
#ifdef FEATURE_TEXTURES
    // Texture coordinates only for the kinds of object that carry a texture: each block
    // runs whenever it is compiled in (llvmpipe's rules), and sphere_uv's atan and asin
    // are long polynomials.
    if (mat.texture >= 0) {
#ifdef FEATURE_SPHERE_TEXTURES
        if (hit_kind == 1)
            uv = sphere_uv(normal);
#endif
#ifdef FEATURE_PLANE_TEXTURES
        if (hit_kind == 2)
            uv = plane_uv(hit_plane, hit);
#endif
#ifdef FEATURE_BOX_TEXTURES
        if (hit_kind == 3)
            uv = box_face_uv(hit_box, hit_face, hit);
#endif
    }
#endif
    origin = hit;
    return true;
}

#ifdef FEATURE_SHADOWS
// The design document's light_intersection, as an any-hit query: is there a surface
// between origin and a point at light_distance along direction? Every material blocks.
bool light_intersection(in vec3 origin, in vec3 direction, in float light_distance)
{
    float dist;
#ifdef FEATURE_SPHERES
    for (int i = 0; i < SPHERE_COUNT; ++i) {
        if (line_sphere_intersection(origin, direction, sphere_at(i), dist) && dist < light_distance)
            return true;
    }
#endif
#ifdef FEATURE_PLANES
    for (int i = 0; i < PLANE_COUNT; ++i) {
        if (line_plane_intersection(origin, direction, plane_at(i), dist) && dist < light_distance)
            return true;
    }
#endif
#ifdef FEATURE_BOXES
    vec3 inv_direction = slab_inverse(direction);
    for (int b = 0; b < BOX_COUNT; ++b) {
        int face;
        if (line_box_intersection(origin, inv_direction, boxes[b].min_material.xyz, boxes[b].max.xyz, dist, face)
            && dist < light_distance)
            return true;
    }
#endif
    return false;
}

// V: the fraction of the light that the point sees (conventions doc: Vogel disc of
// `samples` points facing the shading point hit, Duff et al.'s orthonormal basis). Each
// shadow ray starts on the side of the surface (n facing the arriving ray) it travels
// into: for a sample behind the surface's plane (a light sphere that pierces it) that is
// the back side; shadow_origin is the front side's start, all a point light ever needs.
float light_visibility(in vec3 hit, in vec3 n, in float min_offset, in vec3 shadow_origin, in GpuLight light)
{
    vec3 center = light.position_radius.xyz;
    float radius = light.position_radius.w;
#ifdef FEATURE_SOFT_SHADOWS
    // Any light of radius > 0 is sampled on its disc, one sample included (at the Vogel
    // point k = 0, m = 1, as the conventions doc says): over the window's progressive
    // passes the shifted samples then converge to its soft shadow.
    int samples = int(light.color_samples.w);
    if (radius > 0.0) {
        vec3 w = normalize(center - hit);
        float sign_z = w.z >= 0.0 ? 1.0 : -1.0;
        float a = -1.0 / (sign_z + w.z);
        float b = w.x * w.y * a;
        vec3 s = vec3(1.0 + sign_z * w.x * w.x * a, sign_z * b, -sign_z * w.x);
        vec3 t = vec3(b, sign_z + w.y * w.y * a, -w.y);
        const float GOLDEN_ANGLE = 2.399963229728653;
        vec2 shift = pass_shift();
        vec3 back_origin = offset_from_surface(hit, -n, min_offset);
        int unblocked = 0;
        for (int k = 0; k < samples; ++k) {
            float r = radius * sqrt(fract((float(k) + 0.5) / float(samples) + shift.x));
            float phi = float(k) * GOLDEN_ANGLE + 6.283185307179586 * shift.y;
            vec3 target = center + r * (cos(phi) * s + sin(phi) * t);
            vec3 origin = dot(target - hit, n) >= 0.0 ? shadow_origin : back_origin;
            vec3 to_target = target - origin;
            float distance = length(to_target);
            if (!light_intersection(origin, to_target / distance, distance))
                ++unblocked;
        }
        return float(unblocked) / float(samples);
    }
#endif
    vec3 to_light = center - shadow_origin;
    float distance = length(to_light);
    return light_intersection(shadow_origin, to_light / distance, distance) ? 0.0 : 1.0;
}
#endif

#ifdef FEATURE_LOCAL
// The local term (section 5.6 and the scene format), without the p * phong_factor
// factor: ambient * scene ambient + sum over lights of V * color * (kd N.L + ks (N.H)^n).
// n faces the arriving ray; min_offset is the surface's (next_intersection).
vec3 local_shading(
    in vec3 hit, in vec3 n, in float min_offset, in vec3 direction, in material mat, in bool test_shadows)
{
    vec3 color = mat.ambiant * scene_ambient;
    vec3 shadow_origin = offset_from_surface(hit, n, min_offset);
    for (int i = 0; i < LIGHT_COUNT; ++i) {
        GpuLight light = lights[i];
        vec3 l = normalize(light.position_radius.xyz - hit);
        float n_dot_l = dot(n, l);
        if (n_dot_l <= 0.0)
            continue; // the light is behind the surface: neither term
        float visibility = 1.0;
#ifdef FEATURE_SHADOWS
        if (test_shadows)
            visibility = light_visibility(hit, n, min_offset, shadow_origin, light);
#endif
        if (visibility == 0.0)
            continue;
        vec3 h = normalize(l - direction);
        float n_dot_h = max(dot(n, h), 0.0);
        // pow(0, 0) is undefined in GLSL; the contract's x^0 is 1.
        float highlight = mat.shininess == 0.0 ? 1.0 : (n_dot_h > 0.0 ? pow(n_dot_h, mat.shininess) : 0.0);
        color += visibility * light.color_samples.rgb * (mat.diffuse * n_dot_l + mat.specular * highlight);
    }
    return color;
}
#endif

#ifdef FEATURE_SKYBOX
// The scene's skybox along d (texels.glsl). The full program (--no-specialize) has the
// skybox compiled in whether or not the scene has one: a side of 0 means none. The lookup
// then still clamps to a side of 1 (a clamp to [0, -1] is undefined in GLSL) and
// scene_has_sky() turns what it fetched into black.
texel_lookup sky_lookup(in vec3 d)
{
    return sky_texels(d, ivec2(sky_faces.x, max(sky_faces.y, 1)));
}

bool scene_has_sky()
{
    return sky_faces.y > 0;
}
#endif

// The texels a ray brings back: its surface's texture where it hits a textured surface,
// the sky where it meets nothing. A ray needs one or neither, never both, so one
// bilinear fetch serves both (two would both run: see the top of the file).
vec3 surface_or_sky_texels(bool hit_surface, in material mat, in vec2 uv, in vec3 direction)
{
#if defined(FEATURE_TEXTURES) && defined(FEATURE_SKYBOX)
    bool textured = hit_surface && mat.texture >= 0;
    vec3 fetched = bilinear_texels(textured ? texture_lookup(mat.texture, uv) : sky_lookup(direction));
    return textured || scene_has_sky() ? fetched : vec3(0.0);
#elif defined(FEATURE_TEXTURES)
    // No sky: a ray that escapes sees black (the scene format), not the texels its lookup
    // fetched for the material a miss reports.
    vec3 surface = bilinear_texels(texture_lookup(mat.texture, uv));
    return hit_surface ? surface : vec3(0.0);
#elif defined(FEATURE_SKYBOX)
    return scene_has_sky() ? bilinear_texels(sky_lookup(direction)) : vec3(0.0);
#else
    return vec3(0.0);
#endif
}

// next_intersection with its texels fetched: on a hit mat.diffuse carries the surface's
// texture, on a miss `sky` is what the ray sees of the sky (black without a skybox).
bool next_surface(
    inout vec3 origin, in vec3 direction, out vec3 normal, out material mat, out vec3 sky, out float min_offset)
{
    vec2 uv;
    bool hit_surface = next_intersection(origin, direction, normal, mat, uv, min_offset);
    sky = surface_or_sky_texels(hit_surface, mat, uv, direction);
#ifdef FEATURE_TEXTURES
    if (hit_surface && mat.texture >= 0)
        mat.diffuse = sky;
#endif
    return hit_surface;
}

// The primary ray of pixel (i, j) (j = 0 the top row) through sub-pixel offset o.
vec3 primary_direction(vec2 pixel, vec2 o)
{
    vec2 ndc = vec2(2.0 * (pixel.x + o.x) / image_size.x - 1.0, 1.0 - 2.0 * (pixel.y + o.y) / image_size.y);
    return normalize(ndc.x * camera_right + ndc.y * camera_up + camera_forward);
}

#if defined(FEATURE_TRANSPORT) && !defined(SHADING_PHONG)
// The queue holds QMAX rays, the entries compiled in, which may be fewer than the
// scene's queue_size (the contract's capacity): the specialised shader starts small and
// the host grows QMAX whenever some pixel wanted more (app/gl/RayRenderer), because the
// queue's cost grows with its entries. A pixel whose queue never held more than QMAX rays
// is traced exactly as with queue_size entries; any other pixel counts in
// queue_overflows, and the frame is traced again with more entries.
uniform int queue_size;
layout(binding = 0, offset = 0) uniform atomic_uint queue_overflows;
ray queue[QMAX];
int queue_head;
int queue_count;
bool queue_overflowed;

// Queue slots are read and written through loops over constant indices: unrolled, each
// slot is a register, and an access is a few selects. A plain queue[i] at a per-lane
// index is a scatter or gather (llvmpipe's rules), which made the queue the largest cost
// of the whole shader.
ray queue_load(int index)
{
    ray r = queue[0];
    for (int k = 1; k < QMAX; ++k) {
        if (k == index)
            r = queue[k];
    }
    return r;
}

// Queues `first`, then `second` if has_second, each dropped where the contract drops it:
// too deep, too weak, or no room left among queue_size entries. Both in one pass over
// the slots: an `if` around a second pass would not save it (llvmpipe's rules).
void enqueue_pair(in ray first, in bool has_second, in ray second)
{
    bool wants_first = first.depth <= max_depth && first.power >= min_power && queue_count < queue_size;
    bool keep_first = wants_first && queue_count < QMAX;
    int first_slot = (queue_head + queue_count) % QMAX;
    int count_after_first = queue_count + (keep_first ? 1 : 0);
    bool wants_second = has_second && second.depth <= max_depth && second.power >= min_power
        && count_after_first < queue_size;
    bool keep_second = wants_second && count_after_first < QMAX;
    int second_slot = (queue_head + count_after_first) % QMAX;
    for (int k = 0; k < QMAX; ++k) {
        if (keep_first && k == first_slot)
            queue[k] = first;
        else if (keep_second && k == second_slot)
            queue[k] = second;
    }
    queue_count = count_after_first + (keep_second ? 1 : 0);
    queue_overflowed = queue_overflowed || (wants_first && !keep_first) || (wants_second && !keep_second);
}
#endif

#ifndef SHADING_PHONG
// One ray taken from the queue (section 5.7): the sky on a miss; at a hit the local
// term and, for a mirror or dielectric, the reflected and refracted rays it spawns.
vec3 shade_ray(in ray r)
{
    vec3 hit = r.origin;
    vec3 normal;
    material mat;
    vec3 sky;
    float min_offset;
    bool hit_surface = next_surface(hit, r.direction, normal, mat, sky, min_offset);
    vec3 color = vec3(0.0);
    if (!hit_surface) {
        color = r.power * sky;
    }
    if (hit_surface) {
        // The outward normal says whether the ray enters or leaves; shading uses n,
        // turned against the ray, for both sides of a surface.
        bool arrives_from_outside = dot(r.direction, normal) < 0.0;
        vec3 n = arrives_from_outside ? normal : -normal;
#ifdef FEATURE_LOCAL
        if (mat.phong_factor > 0.0) {
            color = r.power * mat.phong_factor * local_shading(hit, n, min_offset, r.direction, mat, true);
        }
#endif
#ifdef FEATURE_TRANSPORT
        if (mat.phong_factor < 1.0) {
            float q = r.power * (1.0 - mat.phong_factor);
            ray reflected = ray(q, offset_from_surface(hit, n, min_offset), reflection(r.direction, n), r.depth + 1);
            ray refracted = ray(0.0, hit, r.direction, r.depth + 1);
            bool has_refracted = false;
#ifdef FEATURE_REFRACTION
            if (mat.eta > 0.0) {
                float eta = arrives_from_outside ? mat.eta : 1.0 / mat.eta;
                vec3 t;
                float kr = refraction(r.direction, n, -dot(n, r.direction), t, eta);
                reflected.power = q * kr;
                has_refracted = kr < 1.0; // no refracted ray under total internal reflection
                refracted = ray(q * (1.0 - kr), offset_from_surface(hit, -n, min_offset), t, r.depth + 1);
            }
#endif
            // Strongest first, the reflected ray first on a tie.
            bool refracted_first = has_refracted && refracted.power > reflected.power;
            enqueue_pair(refracted_first ? refracted : reflected, has_refracted, refracted_first ? reflected : refracted);
        }
#endif
    }
    return color;
}
#endif

// The colour one primary ray brings to its pixel.
vec3 trace(in vec3 primary)
{
#ifdef SHADING_PHONG
    // The document's comparison mode (section 5.6): the local term of the first hit, no
    // shadows, the skybox where the primary ray meets nothing.
    vec3 origin = vec3(0.0);
    vec3 normal;
    material mat;
    vec3 sky;
    float min_offset;
    if (!next_surface(origin, primary, normal, mat, sky, min_offset))
        return sky;
    vec3 color = vec3(0.0);
#ifdef FEATURE_LOCAL
    vec3 n = dot(primary, normal) < 0.0 ? normal : -normal;
    if (mat.phong_factor > 0.0)
        color = mat.phong_factor * local_shading(origin, n, min_offset, primary, mat, false);
#endif
    return color;
#elif defined(FEATURE_TRANSPORT)
    queue_head = 0;
    queue_count = 0;
    vec3 color = vec3(0.0);
    color = shade_ray(ray(1.0, vec3(0.0), primary, 0));
    while (queue_count > 0) {
        ray r = queue_load(queue_head);
        queue_head = (queue_head + 1) % QMAX;
        --queue_count;
        color += shade_ray(r);
    }
    return color;
#else
    return shade_ray(ray(1.0, vec3(0.0), primary, 0));
#endif
}

void main()
{
#if defined(FEATURE_TRANSPORT) && !defined(SHADING_PHONG)
    queue_overflowed = false;
#endif
    // Pixel (i, j) with j = 0 the top row; GL's rows count from the bottom.
    vec2 pixel = vec2(floor(gl_FragCoord.x), image_size.y - 1.0 - floor(gl_FragCoord.y));
#ifdef FEATURE_SUPERSAMPLING
    // Rank-1 lattice with the golden ratio (conventions doc): evenly spread for any n.
    vec3 sum = vec3(0.0);
    for (int k = 0; k < samples_per_pixel; ++k) {
        vec2 o = vec2((float(k) + 0.5) / float(samples_per_pixel), fract(0.5 + float(k) * 0.6180339887498949));
        sum += trace(primary_direction(pixel, fract(o + pass_shift())));
    }
    frag_color = vec4(sum / float(samples_per_pixel), 1.0);
#else
    frag_color = vec4(trace(primary_direction(pixel, fract(vec2(0.5) + pass_shift()))), 1.0);
#endif
#if defined(FEATURE_TRANSPORT) && !defined(SHADING_PHONG)
    if (queue_overflowed)
        atomicCounterIncrement(queue_overflows);
#endif
}
