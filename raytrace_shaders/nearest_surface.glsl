// The nearest surface along a ray (the design document's next_intersection): through the
// bounding hierarchy (hierarchy.glsl) when the scene has it compiled in, else by brute
// force over every object, in loops over compile-time counts (glsl.frag's
// specialisation); and next_surface, the same with the surface's texels fetched.

// The design document's next_intersection: the nearest surface along the ray. On a hit,
// origin becomes the hit point, normal the surface's outward geometric normal N_g,
// shading_normal the normal shading uses, N_s (docs/tracing-conventions.md, "Triangles":
// a triangle's interpolated vertex normals on N_g's side; N_g for every other surface),
// mat its material, uv the texture coordinates where mat has a texture (the caller fetches
// it: see next_surface) and min_offset the least offset a ray leaving it takes.
bool next_intersection(inout vec3 origin, in vec3 direction, out vec3 normal, out vec3 shading_normal,
                       out material mat, out vec2 uv, out float min_offset)
{
    // The nearest surface's data are copied as the loops find it, at indices known at
    // compile time; read after the loops at the hit's index, each would be a gather
    // (llvmpipe's rules).
    float nearest = 1.0 / 0.0;
    int hit_kind = 0; // 0 nothing, 1 sphere, 2 plane, 3 box, 4 triangle
    int material_index = 0;
    float dist;
    uv = vec2(0.0);
    min_offset = 0.0;
    sphere hit_sphere = sphere(vec3(0.0), 1.0, 0, vec3(0.0, 1.0, 0.0));
    plane hit_plane = plane(vec3(0.0), vec3(0.0, 0.0, 1.0), vec3(1.0, 0.0, 0.0), vec3(0.0, 1.0, 0.0), 0);
    GpuBox hit_box = GpuBox(vec4(0.0), vec4(1.0));
    int hit_face = 0;
#ifdef FEATURE_HIERARCHY
    GpuTriangle hit_triangle = GpuTriangle(vec3(0.0), 0, vec3(1.0, 0.0, 0.0), 0, vec3(0.0, 1.0, 0.0), 0);
    vec3 hit_barycentric = vec3(1.0, 0.0, 0.0);
    hierarchy_nearest(origin, direction, nearest, hit_kind, hit_sphere, hit_plane, hit_box, hit_face, hit_triangle,
                      hit_barycentric);
#endif
#if defined(FEATURE_SPHERES) && !defined(HIERARCHY_SPHERES)
    for (int i = 0; i < SPHERE_COUNT; ++i) {
        sphere s = sphere_at(i);
        if (line_sphere_intersection(origin, direction, s, dist) && dist < nearest) {
            nearest = dist;
            hit_kind = 1;
            hit_sphere = s;
            VIEW_RECORD_OBJECT(i);
        }
    }
#endif
#if defined(FEATURE_PLANES) && !defined(HIERARCHY_PLANES)
    for (int i = 0; i < PLANE_COUNT; ++i) {
        plane p = plane_at(i);
        if (line_plane_intersection(origin, direction, p, dist) && dist < nearest) {
            nearest = dist;
            hit_kind = 2;
            hit_plane = p;
            VIEW_RECORD_OBJECT(SPHERE_COUNT + i);
        }
    }
#endif
#if defined(FEATURE_BOXES) && !defined(HIERARCHY_BOXES)
    vec3 inv_direction = slab_inverse(direction);
    for (int b = 0; b < BOX_COUNT; ++b) {
        int face;
        if (line_box_intersection(origin, inv_direction, boxes[b].min_material.xyz, boxes[b].max.xyz, dist, face)
            && dist < nearest) {
            nearest = dist;
            hit_kind = 3;
            hit_box = boxes[b];
            hit_face = face;
            VIEW_RECORD_OBJECT(SPHERE_COUNT + PLANE_COUNT + int(boxes[b].max.w));
        }
    }
#endif
    if (hit_kind == 0) {
        normal = vec3(0.0);
        shading_normal = vec3(0.0);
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
    shading_normal = normal;
#ifdef FEATURE_TRIANGLES
    // The shading record is read for the nearest triangle only, here (a gather), not per test.
    GpuTriangleShading shading = triangle_shading_at(max(hit_triangle.shading, 0));
    if (hit_kind == 4) {
        normal = normalize(cross(hit_triangle.b - hit_triangle.a, hit_triangle.c - hit_triangle.a));
        material_index = hit_triangle.material;
        // N_s: the vertex normals interpolated, turned to N_g's side where a bent one
        // points away (the conventions doc); N_g where they cancel (opposite vertex normals
        // of a broken file), which normalize would turn into NaN.
        vec3 interpolated = hit_barycentric.x * shading.normal_u[0].xyz + hit_barycentric.y * shading.normal_u[1].xyz
            + hit_barycentric.z * shading.normal_u[2].xyz;
        float side = dot(interpolated, normal);
        shading_normal = dot(interpolated, interpolated) > 0.0 ? normalize(side < 0.0 ? -interpolated : interpolated)
                                                               : normal;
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
            uv = box_face_uv(hit_box.min_material.xyz, hit_box.max.xyz, hit_face, hit);
#endif
#ifdef FEATURE_TRIANGLE_TEXTURES
        if (hit_kind == 4) {
            uv = hit_barycentric.x * vec2(shading.normal_u[0].w, shading.v.x)
                + hit_barycentric.y * vec2(shading.normal_u[1].w, shading.v.y)
                + hit_barycentric.z * vec2(shading.normal_u[2].w, shading.v.z);
        }
#endif
    }
#endif
    origin = hit;
    return true;
}


// next_intersection with its texels fetched: on a hit mat.diffuse carries the surface's
// texture, on a miss `sky` is what the ray sees of the sky (black without a skybox).
bool next_surface(inout vec3 origin, in vec3 direction, out vec3 normal, out vec3 shading_normal, out material mat,
                  out vec3 sky, out float min_offset)
{
    vec2 uv;
    bool hit_surface = next_intersection(origin, direction, normal, shading_normal, mat, uv, min_offset);
    sky = surface_or_sky_texels(hit_surface, mat, uv, direction);
#ifdef FEATURE_TEXTURES
    if (hit_surface && mat.texture >= 0)
        mat.diffuse = sky;
#endif
    return hit_surface;
}
