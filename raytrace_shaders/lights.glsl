// Local light (section 5.6): shadow rays (the document's light_intersection), hard and
// soft shadows, and the Phong term.

#ifdef FEATURE_SHADOWS
// The design document's light_intersection, as an any-hit query: is there a surface
// between origin and a point at light_distance along direction? Every material blocks.
bool light_intersection(in vec3 origin, in vec3 direction, in float light_distance)
{
#ifdef FEATURE_HIERARCHY
    if (hierarchy_blocked(origin, direction, light_distance))
        return true;
#endif
    float dist;
#if defined(FEATURE_SPHERES) && !defined(HIERARCHY_SPHERES)
    for (int i = 0; i < SPHERE_COUNT; ++i) {
        if (line_sphere_intersection(origin, direction, sphere_at(i), dist) && dist < light_distance)
            return true;
    }
#endif
#if defined(FEATURE_PLANES) && !defined(HIERARCHY_PLANES)
    for (int i = 0; i < PLANE_COUNT; ++i) {
        if (line_plane_intersection(origin, direction, plane_at(i), dist) && dist < light_distance)
            return true;
    }
#endif
#if defined(FEATURE_BOXES) && !defined(HIERARCHY_BOXES)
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
// shadow ray starts on the side of the surface (n, the geometric normal facing the
// arriving ray) it travels into: for a sample behind the surface's plane (a light sphere
// that pierces it) that is the back side; shadow_origin is the front side's start, all a
// point light ever needs where shading uses N_g (N.L > 0). With triangles a point light
// may be lit through a bent shading normal from behind N_g: its ray starts at the back.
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
        int k = 0;
        for (; k < samples; ++k) {
            float r = radius * sqrt(fract((float(k) + 0.5) / float(samples) + shift.x));
            float phi = float(k) * GOLDEN_ANGLE + 6.283185307179586 * shift.y;
            vec3 target = center + r * (cos(phi) * s + sin(phi) * t);
            vec3 origin = dot(target - hit, n) >= 0.0 ? shadow_origin : back_origin;
            vec3 to_target = target - origin;
            float distance = length(to_target);
            if (!light_intersection(origin, to_target / distance, distance))
                ++unblocked;
        }
        loop_cut = loop_cut || k < samples;
        return float(unblocked) / float(samples);
    }
#endif
#ifdef FEATURE_TRIANGLES
    vec3 point_origin = dot(center - hit, n) >= 0.0 ? shadow_origin : offset_from_surface(hit, -n, min_offset);
#else
    vec3 point_origin = shadow_origin;
#endif
    vec3 to_light = center - point_origin;
    float distance = length(to_light);
    return light_intersection(point_origin, to_light / distance, distance) ? 0.0 : 1.0;
}
#endif

#ifdef FEATURE_LOCAL
// The local term (section 5.6 and the scene format), without the p * phong_factor
// factor: ambient * scene ambient + sum over lights of V * color * (kd N.L + ks (N.H)^n).
// n_g (the geometric normal) and n_s (the shading normal: N.L, N.H) face the arriving ray;
// shadow rays start on n_g's sides; min_offset is the surface's (next_intersection).
vec3 local_shading(in vec3 hit, in vec3 n_g, in vec3 n_s, in float min_offset, in vec3 direction, in material mat,
                   in bool test_shadows)
{
    vec3 color = mat.ambiant * scene_ambient;
    vec3 shadow_origin = offset_from_surface(hit, n_g, min_offset);
    for (int i = 0; i < LIGHT_COUNT; ++i) {
        GpuLight light = lights[i];
        vec3 l = normalize(light.position_radius.xyz - hit);
        float n_dot_l = dot(n_s, l);
        if (n_dot_l <= 0.0)
            continue; // the light is behind the surface: neither term
        float visibility = 1.0;
#ifdef FEATURE_SHADOWS
        if (test_shadows) {
            visibility = light_visibility(hit, n_g, min_offset, shadow_origin, light);
            VIEW_COUNT_SHADOW_RAYS(light);
        }
#endif
        if (visibility == 0.0)
            continue;
        vec3 h = normalize(l - direction);
        float n_dot_h = max(dot(n_s, h), 0.0);
        // pow(0, 0) is undefined in GLSL; the contract's x^0 is 1.
        float highlight = mat.shininess == 0.0 ? 1.0 : (n_dot_h > 0.0 ? pow(n_dot_h, mat.shininess) : 0.0);
        color += visibility * light.color_samples.rgb * (mat.diffuse * n_dot_l + mat.specular * highlight);
    }
    return color;
}
#endif
