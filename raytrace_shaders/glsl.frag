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
//   FEATURE_HIERARCHY      objects found through the bounding hierarchy (hierarchy.glsl),
//                          not by the brute-force loops: scenes past the crossover count

// One module a job, in the order each needs the last:
#include "geometry.glsl"
#include "optics.glsl"
#include "texels.glsl"
#include "boxes.glsl"
#include "scene_buffers.glsl"
#include "surface_texels.glsl"
#include "hierarchy.glsl"
#include "nearest_surface.glsl"
#include "lights.glsl"
#include "ray_queue.glsl"

// This shader is written for how llvmpipe runs it, stated once, with the measurements, in
// docs/performance.md, "How llvmpipe runs this shader" ("llvmpipe's rules" below): both
// sides of every `if` run; a loop's body runs at least once; a uniform read at a
// compile-time index is one load, at a per-lane index a gather. So what a scene does not
// use is compiled out (app/shader/ShaderFeatures) rather than branched around.

out vec4 frag_color;

// The primary ray of pixel (i, j) (j = 0 the top row) through sub-pixel offset o.
vec3 primary_direction(vec2 pixel, vec2 o)
{
    vec2 ndc = vec2(2.0 * (pixel.x + o.x) / image_size.x - 1.0, 1.0 - 2.0 * (pixel.y + o.y) / image_size.y);
    return normalize(ndc.x * camera_right + ndc.y * camera_up + camera_forward);
}

#ifndef SHADING_PHONG
// One ray taken from the queue (section 5.7): the sky on a miss; at a hit the local
// term and, for a mirror or dielectric, the reflected and refracted rays it spawns.
vec3 shade_ray(in ray r)
{
    vec3 hit = r.origin;
    vec3 normal;
    material mat;
    vec3 sky;
    bool hit_surface = next_surface(hit, r.direction, normal, mat, sky);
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
            color = r.power * mat.phong_factor * local_shading(hit, n, r.direction, mat, true);
        }
#endif
#ifdef FEATURE_TRANSPORT
        if (mat.phong_factor < 1.0) {
            float q = r.power * (1.0 - mat.phong_factor);
            ray reflected = ray(q, offset_from_surface(hit, n), reflection(r.direction, n), r.depth + 1);
            ray refracted = ray(0.0, hit, r.direction, r.depth + 1);
            bool has_refracted = false;
#ifdef FEATURE_REFRACTION
            if (mat.eta > 0.0) {
                float eta = arrives_from_outside ? mat.eta : 1.0 / mat.eta;
                vec3 t;
                float kr = refraction(r.direction, n, -dot(n, r.direction), t, eta);
                reflected.power = q * kr;
                has_refracted = kr < 1.0; // no refracted ray under total internal reflection
                refracted = ray(q * (1.0 - kr), offset_from_surface(hit, -n), t, r.depth + 1);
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
    if (!next_surface(origin, primary, normal, mat, sky))
        return sky;
    vec3 color = vec3(0.0);
#ifdef FEATURE_LOCAL
    vec3 n = dot(primary, normal) < 0.0 ? normal : -normal;
    if (mat.phong_factor > 0.0)
        color = mat.phong_factor * local_shading(origin, n, primary, mat, false);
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
