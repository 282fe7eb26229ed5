// Triangles: the watertight ray-triangle test of Woop, Benthin and Wald, "Watertight
// Ray/Triangle Intersection", JCGT 2(1), 2013. Standalone (no scene buffers): glsl.frag and
// the numerics harness (tests/test_shader_numerics.cpp) compile this very text.
//
// Watertight: the ray is made the +z axis of a sheared frame, once per ray; each vertex is
// taken to that frame by operations on the vertex and the ray alone, so a vertex shared by
// two triangles lands on the same float point in both, and the edge functions of a shared
// edge are the same two rounded products subtracted in the opposite order: exact negatives
// (`precise` keeps the compiler from fusing one product into an fma, which would break
// that). A ray through an edge then sees it inside (>= 0 or <= 0) from at least one side:
// no crack between triangles that share it (docs/tracing-conventions.md, "Triangles").
//
// The paper recomputes an edge function that comes out exactly 0 in double precision.
// GLSL 4.50 has doubles, but llvmpipe runs both sides of every branch (docs/performance.md),
// so that fallback would cost every test of every triangle three double products. Without
// it a 0 counts as inside on both sides of the edge: a ray that passes within one rounding
// of an edge may hit both triangles that share it (the nearer wins, at the same distance
// to rounding), never neither; and a ray within one rounding of an edge's line, just
// beyond a vertex, may hit a triangle at that vertex. Neither is visible.

// The per-ray part of the test (section 3 of the paper): kz the dominant axis of the
// direction, kx and ky the other two (swapped where direction[kz] < 0, which keeps the
// triangles' winding), and the shear taking the direction to (0, 0, 1).
struct triangle_ray {
    int kx;
    int ky;
    int kz;
    vec3 shear; // Sx, Sy, Sz
};

triangle_ray triangle_ray_setup(in vec3 direction)
{
    vec3 a = abs(direction);
    int kz = a.x > a.y ? (a.x > a.z ? 0 : 2) : (a.y > a.z ? 1 : 2);
    int kx = kz == 2 ? 0 : kz + 1; // (kz + 1) mod 3, without an integer division per lane
    int ky = kx == 2 ? 0 : kx + 1;
    if (direction[kz] < 0.0) {
        int swapped = kx;
        kx = ky;
        ky = swapped;
    }
    float dz = direction[kz];
    return triangle_ray(kx, ky, kz, vec3(direction[kx] / dz, direction[ky] / dz, 1.0 / dz));
}

// Vertex p relative to the ray's origin in the sheared frame: (x, y) where the ray is the
// z axis, z scaled so that it is the distance along the ray.
vec3 sheared_vertex(in vec3 p, in vec3 origin, in triangle_ray tr)
{
    vec3 q = p - origin;
    float z = q[tr.kz];
    return vec3(q[tr.kx] - tr.shear.x * z, q[tr.ky] - tr.shear.y * z, tr.shear.z * z);
}

// Where the ray meets triangle (a, b, c): dist > 0 along the unit direction and the
// barycentric weights of a, b, c at the hit. Edges and corners belong to the triangle; a
// triangle seen edge-on or of zero area (det = 0) is missed.
bool line_triangle_intersection(in vec3 origin, in triangle_ray tr, in vec3 a, in vec3 b, in vec3 c,
                                out float dist, out vec3 barycentric)
{
    vec3 A = sheared_vertex(a, origin, tr);
    vec3 B = sheared_vertex(b, origin, tr);
    vec3 C = sheared_vertex(c, origin, tr);
    // The scaled barycentric coordinates: twice the signed areas the ray's point makes
    // with each edge (U opposite a, V opposite b, W opposite c).
    precise float U = C.x * B.y - C.y * B.x;
    precise float V = A.x * C.y - A.y * C.x;
    precise float W = B.x * A.y - B.y * A.x;
    dist = 0.0;
    barycentric = vec3(0.0);
    bool outside = (U < 0.0 || V < 0.0 || W < 0.0) && (U > 0.0 || V > 0.0 || W > 0.0);
    float det = U + V + W;
    if (outside || det == 0.0)
        return false;
    float inv_det = 1.0 / det;
    dist = (U * A.z + V * B.z + W * C.z) * inv_det;
    barycentric = vec3(U, V, W) * inv_det;
    return dist > 0.0;
}
