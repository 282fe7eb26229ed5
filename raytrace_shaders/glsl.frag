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
//   FEATURE_SPHERES FEATURE_PLANES FEATURE_BOXES   geometry present (boxes: axis-aligned)
//   FEATURE_TRIANGLES      meshes' triangles or boxes with a transform, always found through
//                          the hierarchy (HIERARCHY_TRIANGLES); shading uses N_s
//                          (docs/tracing-conventions.md, "Triangles")
//   FEATURE_LOCAL          some material has phong_factor > 0
//   FEATURE_SHADOWS        ... and there are lights: shadow rays
//   FEATURE_SOFT_SHADOWS   some light has a radius > 0
//   FEATURE_TRANSPORT      some material has phong_factor < 1: the ray queue
//   FEATURE_REFRACTION     some such material has eta > 0
//   FEATURE_TEXTURES       some object's material has a texture; FEATURE_SPHERE_TEXTURES,
//                          FEATURE_PLANE_TEXTURES, FEATURE_BOX_TEXTURES,
//                          FEATURE_TRIANGLE_TEXTURES: on which kind
//   FEATURE_SKYBOX         a skybox, else black
//   FEATURE_SUPERSAMPLING  samples_per_pixel > 1
//   SHADING_PHONG          render.shading "phong": local term of the first hit only
//   FEATURE_HIERARCHY      objects found through the bounding hierarchy (hierarchy.glsl),
//                          not by the brute-force loops: scenes past the crossover count
// and at most one teaching view instead of the picture (views.glsl): VIEW_HEATMAP,
// VIEW_NORMALS, VIEW_DEPTH, VIEW_OBJECT_ID (app/shader/ViewDefines).

// One module a job, in the order each needs the last:
#include "loop_budget.glsl"
#include "geometry.glsl"
#include "optics.glsl"
#include "texels.glsl"
#include "boxes.glsl"
#include "triangles.glsl"
#include "scene_buffers.glsl"
#include "views.glsl"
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

layout(location = 0) out vec4 frag_color;
// What the host must know of each pixel's draw, read back and counted by app/gl/RayRenderer
// after each draw: an integer render target, since OpenGL 4.1 has no atomic counters.
// Integer targets are never blended, so every draw writes its own flags.
layout(location = 1) out uint pixel_flags;
const uint FLAG_QUEUE_OVERFLOWED = 1u; // a ray the scene's queue_size had room for found none among QMAX
const uint FLAG_LOOP_CUT = 2u;         // llvmpipe's loop budget cut the pixel short (loop_budget.glsl)
const int FLAG_QUEUE_PEAK_SHIFT = 2;   // bits 2 .. 7: queue_peak_flags() (ray_queue.glsl)

// The primary ray of pixel (i, j) (j = 0 the top row) through sub-pixel offset o.
vec3 primary_direction(vec2 pixel, vec2 o)
{
    vec2 ndc = vec2(2.0 * (pixel.x + o.x) / image_size.x - 1.0, 1.0 - 2.0 * (pixel.y + o.y) / image_size.y);
    return normalize(ndc.x * camera_right + ndc.y * camera_up + camera_forward);
}

// The side of the surface (the normal n_g, N_g turned against the arriving ray, or its
// opposite) that a ray leaving the surface along d travels into, for its offset: the
// conventions doc's sign(d . N_g). Without triangles every surface shades with N_g, so a
// reflected ray always leaves on n_g's side and a refracted one on the other (`expected`),
// and that is what the shader says without computing it.
vec3 leaving_side(in vec3 n_g, in vec3 d, in vec3 expected)
{
#ifdef FEATURE_TRIANGLES
    return dot(d, n_g) >= 0.0 ? n_g : -n_g;
#else
    return expected;
#endif
}

// cos(theta_i) = -D . n_s for Fresnel and Snell. A bent shading normal seen nearly edge-on
// can face away from the ray even turned with N_g (D . N_s > 0): the conventions doc clamps
// the cosine to 0 there, so kr = 1 and a dielectric reflects all of it. Without triangles
// n_s is N_g facing the ray, and the clamp is not compiled in.
float incidence_cosine(in vec3 d, in vec3 n_s)
{
#ifdef FEATURE_TRIANGLES
    return max(-dot(n_s, d), 0.0);
#else
    return -dot(n_s, d);
#endif
}

#ifndef SHADING_PHONG
// One ray taken from the queue (section 5.7): the sky on a miss; at a hit the local
// term and, for a mirror or dielectric, the reflected and refracted rays it spawns.
vec3 shade_ray(in ray r)
{
    VIEW_COUNT_QUEUE_RAY();
    vec3 hit = r.origin;
    vec3 normal;
    vec3 shading_normal;
    material mat;
    vec3 sky;
    float min_offset;
    bool hit_surface = next_surface(hit, r.direction, normal, shading_normal, mat, sky, min_offset);
    vec3 color = vec3(0.0);
    if (!hit_surface) {
        color = r.power * sky;
    }
    if (hit_surface) {
        // The outward geometric normal says whether the ray enters or leaves and which side
        // a new ray starts on (n_g); the local term, reflection, refraction and Fresnel use
        // the shading normal n_s. Both are turned against the ray together.
        bool arrives_from_outside = dot(r.direction, normal) < 0.0;
        vec3 n_g = arrives_from_outside ? normal : -normal;
        vec3 n_s = arrives_from_outside ? shading_normal : -shading_normal;
#ifdef FEATURE_LOCAL
        if (mat.phong_factor > 0.0) {
            color = r.power * mat.phong_factor * local_shading(hit, n_g, n_s, min_offset, r.direction, mat, true);
        }
#endif
#ifdef FEATURE_TRANSPORT
        if (mat.phong_factor < 1.0) {
            float q = r.power * (1.0 - mat.phong_factor);
            vec3 mirrored = reflection(r.direction, n_s);
            ray reflected
                = ray(q, offset_from_surface(hit, leaving_side(n_g, mirrored, n_g), min_offset), mirrored, r.depth + 1);
            ray refracted = ray(0.0, hit, r.direction, r.depth + 1);
            bool has_refracted = false;
#ifdef FEATURE_REFRACTION
            if (mat.eta > 0.0) {
                float eta = arrives_from_outside ? mat.eta : 1.0 / mat.eta;
                vec3 t;
                float kr = refraction(r.direction, n_s, incidence_cosine(r.direction, n_s), t, eta);
                reflected.power = q * kr;
                has_refracted = kr < 1.0; // no refracted ray under total internal reflection
                refracted = ray(q * (1.0 - kr), offset_from_surface(hit, leaving_side(n_g, t, -n_g), min_offset), t,
                                r.depth + 1);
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
    VIEW_COUNT_QUEUE_RAY();
    vec3 origin = vec3(0.0);
    vec3 normal;
    vec3 shading_normal;
    material mat;
    vec3 sky;
    float min_offset;
    if (!next_surface(origin, primary, normal, shading_normal, mat, sky, min_offset))
        return sky;
    vec3 color = vec3(0.0);
#ifdef FEATURE_LOCAL
    bool arrives_from_outside = dot(primary, normal) < 0.0;
    vec3 n_g = arrives_from_outside ? normal : -normal;
    vec3 n_s = arrives_from_outside ? shading_normal : -shading_normal;
    if (mat.phong_factor > 0.0)
        color = mat.phong_factor * local_shading(origin, n_g, n_s, min_offset, primary, mat, false);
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
    loop_cut = loop_cut || queue_count > 0;
    return color;
#else
    return shade_ray(ray(1.0, vec3(0.0), primary, 0));
#endif
}

#ifdef VIEW_OF_PRIMARY_HIT
// The normals, depth and object-id views: what the ray through the pixel's centre meets
// first (the camera is at the origin of the packed scene), 0 where it meets nothing.
vec3 primary_hit_view(in vec2 pixel)
{
    vec3 origin = vec3(0.0);
    vec3 normal;
    vec3 shading_normal;
    material mat;
    vec2 uv;
    float min_offset; // no ray leaves this hit
    if (!next_intersection(origin, primary_direction(pixel, vec2(0.5)), normal, shading_normal, mat, uv, min_offset))
        return vec3(0.0);
#if defined(VIEW_NORMALS)
    return shading_normal; // N_g but for a smooth triangle's (docs/views.md)
#elif defined(VIEW_DEPTH)
    return vec3(length(origin));
#else
    return vec3(float(view_hit_object + 1), 0.0, 0.0);
#endif
}
#endif

void main()
{
    // llvmpipe also runs this shader for lanes that no pixel shows, helper invocations in
    // GLSL's words: their buffer loads read zeros, but their loops run as long as a real
    // pixel's would, and with the lanes of real pixels (docs/performance.md, "Triangles").
    // They trace nothing: no pixel shows their colour. The full-screen triangle covers the
    // whole viewport, so its only helpers are the lanes of a 2x2 quad that stick out past
    // an odd width or height, outside the image (gl_HelperInvocation is GLSL 4.50's).
    if (any(greaterThanEqual(gl_FragCoord.xy, image_size))) {
        frag_color = vec4(0.0);
        pixel_flags = 0u;
        return;
    }
#if defined(FEATURE_TRANSPORT) && !defined(SHADING_PHONG)
    queue_overflowed = false;
    queue_peak = 0;
#endif
    loop_cut = false;
    // Pixel (i, j) with j = 0 the top row; GL's rows count from the bottom.
    vec2 pixel = vec2(floor(gl_FragCoord.x), image_size.y - 1.0 - floor(gl_FragCoord.y));
#if defined(VIEW_OF_PRIMARY_HIT)
    frag_color = vec4(primary_hit_view(pixel), 1.0);
#elif defined(FEATURE_SUPERSAMPLING)
    // Rank-1 lattice with the golden ratio (conventions doc): evenly spread for any n.
    // This draw traces samples sample_first .. sample_first + sample_count - 1 of the
    // pixel's samples_per_pixel, and the host sums the draws (loop_budget.glsl).
    vec3 sum = vec3(0.0);
    int k = sample_first;
    for (; k < sample_first + sample_count; ++k) {
        vec2 o = vec2((float(k) + 0.5) / float(samples_per_pixel), fract(0.5 + float(k) * 0.6180339887498949));
        sum += trace(primary_direction(pixel, fract(o + pass_shift())));
    }
    loop_cut = loop_cut || k < sample_first + sample_count;
    frag_color = vec4(sum / float(samples_per_pixel), 1.0);
#else
    frag_color = vec4(trace(primary_direction(pixel, fract(vec2(0.5) + pass_shift()))), 1.0);
#endif
#ifdef VIEW_HEATMAP
    frag_color = vec4(float(view_queue_rays), float(view_shadow_rays), float(view_queue_rays + view_shadow_rays), 1.0);
#endif
    pixel_flags = loop_cut ? FLAG_LOOP_CUT : 0u;
#if defined(FEATURE_TRANSPORT) && !defined(SHADING_PHONG) && !defined(VIEW_OF_PRIMARY_HIT)
    if (queue_overflowed)
        pixel_flags |= FLAG_QUEUE_OVERFLOWED;
    pixel_flags |= queue_peak_flags() << FLAG_QUEUE_PEAK_SHIFT;
#endif
}
