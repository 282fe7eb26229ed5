// Geometry of the tracer: the design document's structs and its two intersection
// routines (sections 4.2.1, 5.3, 5.4), Included by glsl.frag and by the shader unit
// harness (tests), so both run this very code.
//
// Numerics: the GPU works in single precision in camera-relative coordinates (the
// host shifts the scene by the camera position in double precision), so |origin| is
// small for everything near the viewer. Directions are unit length.

// A surface's optical properties (section 4.2.1). `texture` is an index into the
// texture table, -1 for none; where set, its colour replaces `diffuse`.
struct material {
    float phong_factor; // between 0 and 1: share of the local (Phong) term
    vec3 ambiant;       // the document's spelling, kept
    vec3 diffuse;
    vec3 specular;
    float shininess;
    float eta;          // 0: perfect mirror; > 0: relative index n2/n1 (section 5.5)
    int texture;
};

// The document's sphere and plane hold their material; the scene format names
// materials and shares them between objects, so here `mat` is the index into the
// material table.
// `anchor` is the point of the surface nearest the camera, found in double on the host
// (app/gl/SceneBuffers: sphereAnchor) and rounded to float: line_sphere_intersection
// measures an origin from it, where float still has the digits (see there).
struct sphere {
    vec3 center;
    float radius;
    int mat;
    vec3 anchor;
};

// A bounded parallelogram from `point` spanned by `width` and `height`;
// normal = normalize(width x height) (right-handed, section 4.2.1).
struct plane {
    vec3 point;
    vec3 normal;
    vec3 width;
    vec3 height;
    int mat;
};

struct ray {
    float power;   // share of the pixel this ray still carries (the primary ray 1)
    vec3 origin;
    vec3 direction;
    int depth;     // 0 for the primary ray, k + 1 for a ray spawned by a ray of depth k
};

// Section 5.3: |O + tD - C| = R with |D| = 1, so a = 1 and b/2 = D.(O - C).
// Returns the nearest t > 0; from inside the sphere (c < 0) that is the far root.
bool line_sphere_intersection(in vec3 origin, in vec3 direction, in sphere s, out float dist)
{
    vec3 f = origin - s.center;
    float half_b = dot(direction, f);
    // Discriminant/4 = R^2 - |f - (f.D)D|^2, with the squared distance of the centre from
    // the line: the textbook b^2 - 4ac subtracts two nearly equal large numbers when
    // |f| >> R and loses every digit (pbrt-v4, Ray Tracing Gems ch. 7). (As a product
    // (R - m)(R + m) it cost a square root more, for no row of the numerics tables.)
    vec3 miss = f - half_b * direction;
    float discriminant = s.radius * s.radius - dot(miss, miss);
    dist = 0.0;
    if (discriminant < 0.0)
        return false;
    // c = |f|^2 - R^2 measured from the anchor S: with g = O - S, c = g.(g + 2 (S - C)),
    // exact for the sphere through S about S - (S - C), whose surface near S is the
    // sphere's. |f| itself is ~R for an origin near a huge sphere and float keeps it to
    // half an ulp of R: (|f| - R)(|f| + R) made c 0 for a ray that a glass plane sent on
    // from 4.6e-4 above a ground of radius 1e4 (half an ulp: 4.9e-4), so its near root was
    // dropped and it was traced inside the ground (tests/data/differential/
    // glass_plane_over_glass_ground_*). The terms of g.(g + 2 (S - C)) are as small as O is
    // near the camera, where rays start from surfaces within float's reach of a big sphere.
    vec3 g = origin - s.anchor;
    float c = dot(g, g + 2.0 * (s.anchor - s.center));
    // q = -(b/2 + sign(b) sqrt(disc)); the roots are q and c/q (a = 1): no cancellation.
    float q = -(half_b + (half_b >= 0.0 ? 1.0 : -1.0) * sqrt(discriminant));
    if (q == 0.0)
        return false; // the line touches the sphere exactly at its own origin
    float t_near = min(q, c / q);
    float t_far = max(q, c / q);
    // The document's rule, as the nearest root beyond the origin: from inside (c < 0) that
    // is the far one. Not chosen by the sign of c: an origin on the surface as float sees
    // it (c = 0, e.g. a ray offset by less than a float step near a sphere of radius 1e4)
    // has roots 0 and the far side, and t = 0 is no hit (tests/test_shader_numerics.cpp).
    dist = t_near > 0.0 ? t_near : t_far;
    return dist > 0.0;
}

// Rounding error bound of a triple product relative to its terms' size: 16 unit roundoffs (2^-24),
// covering the dozen operations of u and v with room to spare.
const float EDGE_SLACK = 16.0 * 5.96e-8;

// Section 5.4: solve O + tD = P + u w + v h by Cramer's rule with the triple products
// the document rearranges; the hit is inside for 0 <= u, v <= 1 (edges included).
bool line_plane_intersection(in vec3 origin, in vec3 direction, in plane p, out float dist)
{
    vec3 d_cross_h = cross(direction, p.height);
    float det = dot(p.width, d_cross_h); // = -(w x h).D: zero when the ray is parallel
    dist = 0.0;
    if (det == 0.0)
        return false;
    float inv_det = 1.0 / det;
    vec3 e = origin - p.point;
    // The edge rule, widened by u's and v's own rounding error (EDGE_SLACK times the size of
    // the terms of their triple products over det): two faces that share an edge, a box's,
    // could otherwise both reject a ray through it, a crack (tests/test_shader_numerics.cpp).
    // An edge moves outward by ~1e-6 of its distance from the ray's origin: far below a pixel.
    // |D x h| <= |h| (|D| = 1): the bound uses |h|, the same for every lane, for one square
    // root less per test.
    float e_length = length(e);
    float u_slack = EDGE_SLACK * e_length * length(p.height) * abs(inv_det);
    float u = dot(e, d_cross_h) * inv_det;
    if (u < -u_slack || u > 1.0 + u_slack)
        return false;
    vec3 e_cross_w = cross(e, p.width);
    float v_slack = EDGE_SLACK * e_length * length(p.width) * abs(inv_det);
    float v = dot(direction, e_cross_w) * inv_det;
    if (v < -v_slack || v > 1.0 + v_slack)
        return false;
    dist = dot(p.height, e_cross_w) * inv_det;
    return dist > 0.0;
}

// Where on a plane a point lies, as (u, v) over width and height (for textures).
vec2 plane_uv(in plane p, in vec3 hit)
{
    vec3 e = hit - p.point;
    vec3 n = cross(p.width, p.height);
    float inv_n2 = 1.0 / dot(n, n);
    return vec2(dot(cross(e, p.height), n), dot(cross(p.width, e), n)) * inv_n2;
}

// Offset for a ray that starts on a surface (docs/tracing-conventions.md): 1e-4 of the
// point's magnitude plus one, far above the float rounding of the hit point (about
// 1e-7 relative) and far below any feature of a scene, and at least min_offset, what the
// surface itself asks for (SPHERE_OFFSET_RELATIVE). Applied along the normal, not the ray,
// so grazing rays do not re-hit their own surface.
const float SURFACE_OFFSET_RELATIVE = 1e-4;

// A sphere's min_offset relative to its radius: 2^-20, 16 unit roundoffs. Float knows a
// sphere's surface only to some 8 ulps of R (f = O - C, its length and the re-projected hit
// point each round at the scale of R), and eps(P) scales with the hit's distance from the
// camera, not with R: near the viewer of a ground sphere of radius 7.6e3 it was 1.5 ulps of
// R, inside one of 1.9e6 a tenth of one, and line_sphere_intersection, seeing such an origin
// on the wrong side, had the ray re-hit its own surface at t ~ 0
// (tests/data/differential/*_ground_*).
const float SPHERE_OFFSET_RELATIVE = 9.5367431640625e-7;

vec3 offset_from_surface(in vec3 hit, in vec3 side_normal, in float min_offset)
{
    vec3 a = abs(hit);
    return hit + side_normal * max(SURFACE_OFFSET_RELATIVE * (1.0 + max(a.x, max(a.y, a.z))), min_offset);
}
