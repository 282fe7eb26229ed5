// Axis-aligned boxes: the slab test that finds where a ray meets a box's six faces, and
// each face's normal and texture coordinates. Standalone (no scene buffers): glsl.frag
// and the numerics harness (tests/test_shader_numerics.cpp) compile this very text.

// A box is its six bounded faces (the scene format). A ray meets them where it enters
// the slab intersection of the box (from outside) or leaves it (from inside), so the
// slab test finds the same hit as the six plane tests at a fraction of the cost. Faces
// are numbered as app/scene's boxFaces lists them: 0 -X, 1 +X, 2 -Y, 3 +Y, 4 -Z, 5 +Z.
bool line_box_intersection(
    in vec3 origin, in vec3 inv_direction, in vec3 box_min, in vec3 box_max, out float dist, out int face)
{
    vec3 t0 = (box_min - origin) * inv_direction;
    vec3 t1 = (box_max - origin) * inv_direction;
    vec3 lo = min(t0, t1), hi = max(t0, t1);
    float enter = max(max(lo.x, lo.y), lo.z);
    float leave = min(min(hi.x, hi.y), hi.z);
    dist = 0.0;
    face = 0;
    if (leave < enter || leave <= 0.0)
        return false;
    bool from_outside = enter > 0.0;
    dist = from_outside ? enter : leave;
    vec3 t_axis = from_outside ? lo : hi;
    int axis = t_axis.x == dist ? 0 : (t_axis.y == dist ? 1 : 2);
    // Entering through a face means travelling against its outward normal; leaving, along it.
    bool positive_face = from_outside ? inv_direction[axis] < 0.0 : inv_direction[axis] > 0.0;
    face = 2 * axis + (positive_face ? 1 : 0);
    return true;
}

// 1/direction for the slab test, with zero components replaced by a tiny number so that
// 0 * infinity never makes a NaN for a ray that starts on a face plane.
vec3 slab_inverse(in vec3 direction)
{
    return 1.0 / mix(direction, vec3(1e-30), equal(direction, vec3(0.0)));
}


vec3 box_face_normal(int face)
{
    vec3 n = vec3(0.0);
    n[face / 2] = (face % 2 == 1) ? 1.0 : -1.0;
    return n;
}

// (u, v) over the face's width and height as boxFaces spans them.
vec2 box_face_uv(in vec3 box_min, in vec3 box_max, int face, in vec3 hit)
{
    vec3 rel = (hit - box_min) / (box_max - box_min);
    if (face == 0) return rel.zy;
    if (face == 1) return rel.yz;
    if (face == 2) return rel.xz;
    if (face == 3) return rel.zx;
    if (face == 4) return rel.yx;
    return rel.xy;
}

// Whether the ray meets the bounds lo..hi before `limit` (for the hierarchy's nodes: the
// nearest hit so far, or the light's distance). The slab test as line_box_intersection's:
// inv_direction is finite (slab_inverse), so an origin on a face plane gives t = 0, never
// 0 * inf = NaN; a ray that starts inside is entered at t = 0; touching counts as entering.
bool bounds_entered(in vec3 origin, in vec3 inv_direction, in vec3 lo, in vec3 hi, in float limit)
{
    vec3 t0 = (lo - origin) * inv_direction;
    vec3 t1 = (hi - origin) * inv_direction;
    vec3 near = min(t0, t1), far = max(t0, t1);
    float enter = max(max(near.x, near.y), max(near.z, 0.0));
    float leave = min(min(far.x, far.y), far.z);
    return enter <= leave && enter <= limit;
}
