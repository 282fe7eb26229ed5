// The bounding volume hierarchy (app/hierarchy, packed by app/gl/SceneBuffers): the
// nearest hit and the shadow rays' any hit, without testing every object.
//
// Stackless: nodes are in depth-first order with a skip link each, so a ray that enters
// an inner node goes on to the next node, and one that misses a node, or has tested a
// leaf's objects, follows the skip link. On llvmpipe a per-lane stack would live in
// memory and be reached by scatters and gathers, the queue's old cost (docs/performance.md);
// here a step is one node read, one slab test and a leaf's few objects. A walk visits
// each node once at most, so the node count bounds its steps; written as that bounded
// loop rather than `while (node >= 0)`, the same walk ran 20x faster on llvmpipe
// (docs/performance.md, "The bounding hierarchy").
//
// The objects are in leaf order; each carries its number in the scene for the object-id
// view (views.glsl): a sphere's material_index.y, a plane's width.w, a box's max.w, a
// triangle's object.
//
// Leaves hold objects of one kind (the kinds' subtrees are chained), each tested by that
// kind's routine from geometry.glsl / boxes.glsl, so the image is that of the brute-force
// loops of nearest_surface.glsl (tested: tests/test_ray_renderer.cpp). Only the kinds
// with many objects are in it (HIERARCHY_SPHERES, _PLANES, _BOXES): a kind's test runs
// for every leaf slot whatever the leaf's kind (llvmpipe's rules), so a scene's few
// walls and floors stay in the loops. Triangles (HIERARCHY_TRIANGLES: meshes, boxes with
// a transform) have no loop: they are always here, tested by triangles.glsl's watertight
// test with the ray's shear made once per walk; the walk keeps the nearest triangle's
// barycentric weights, and next_intersection reads its shading record once, after it.

#ifdef FEATURE_HIERARCHY
// The buffers are read as integer buffer textures (texelFetch, 16 bytes a texel), not as
// storage buffers: on llvmpipe a storage-buffer load at a per-lane index is a loop over
// the lanes, a texel fetch a gather, and a walk reading its nodes by texelFetch ran 23
// times faster (docs/performance.md, "The bounding hierarchy"). The bytes are those
// app/gl/SceneBuffers.h pins for std430; floats come back through intBitsToFloat, exact.
uniform isamplerBuffer hierarchy_nodes;            // 2 texels a node
uniform isamplerBuffer hierarchy_spheres;          // 3 a sphere
uniform isamplerBuffer hierarchy_planes;           // 4 a plane
uniform isamplerBuffer hierarchy_boxes;            // 2 a box
uniform isamplerBuffer hierarchy_triangles;        // 3 a triangle
uniform isamplerBuffer hierarchy_triangle_shading; // 4 a shading record

struct GpuNode {
    vec3 lo;        // lower corner, rounded outward
    int skip;       // the next node once this one is missed or done; -1: the end
    vec3 hi;        // upper corner, rounded outward
    int leaf;       // first << 6 | count << 2 | kind; count 0: an inner node
};
GpuNode node_at(in int index)
{
    ivec4 a = texelFetch(hierarchy_nodes, 2 * index);
    ivec4 b = texelFetch(hierarchy_nodes, 2 * index + 1);
    return GpuNode(intBitsToFloat(a.xyz), a.w, intBitsToFloat(b.xyz), b.w);
}
// A sphere's centre, radius and anchor, all its test needs: its material and number (the
// third texel) are read once, for the nearest hit, after the walk.
sphere leaf_sphere_shape(in int index)
{
    vec4 center_radius = intBitsToFloat(texelFetch(hierarchy_spheres, 3 * index));
    vec3 anchor = intBitsToFloat(texelFetch(hierarchy_spheres, 3 * index + 1).xyz);
    return sphere(center_radius.xyz, center_radius.w, 0, anchor);
}
ivec4 leaf_sphere_material_index(in int index)
{
    return texelFetch(hierarchy_spheres, 3 * index + 2);
}
GpuPlane leaf_plane_at(in int index)
{
    return GpuPlane(intBitsToFloat(texelFetch(hierarchy_planes, 4 * index)),
                    intBitsToFloat(texelFetch(hierarchy_planes, 4 * index + 1)),
                    intBitsToFloat(texelFetch(hierarchy_planes, 4 * index + 2)),
                    intBitsToFloat(texelFetch(hierarchy_planes, 4 * index + 3)));
}
GpuBox leaf_box_at(in int index)
{
    return GpuBox(intBitsToFloat(texelFetch(hierarchy_boxes, 2 * index)),
                  intBitsToFloat(texelFetch(hierarchy_boxes, 2 * index + 1)));
}
// 48 bytes a triangle, 64 a shading record (app/gl/SceneBuffers.h).
struct GpuTriangle {
    vec3 a;         // vertices relative to the camera, counter-clockwise around the outside
    int object;     // its number in the scene (docs/views.md)
    vec3 b;
    int material;
    vec3 c;
    int shading;    // its record in triangle_shading
};
struct GpuTriangleShading {
    vec4 normal_u[3]; // xyz the unit vertex normal, w the vertex's u
    vec4 v;           // the three vertices' v
};
GpuTriangle leaf_triangle_at(in int index)
{
    ivec4 a = texelFetch(hierarchy_triangles, 3 * index);
    ivec4 b = texelFetch(hierarchy_triangles, 3 * index + 1);
    ivec4 c = texelFetch(hierarchy_triangles, 3 * index + 2);
    return GpuTriangle(intBitsToFloat(a.xyz), a.w, intBitsToFloat(b.xyz), b.w, intBitsToFloat(c.xyz), c.w);
}
GpuTriangleShading triangle_shading_at(in int index)
{
    vec4 normal_u[3] = vec4[3](intBitsToFloat(texelFetch(hierarchy_triangle_shading, 4 * index)),
                               intBitsToFloat(texelFetch(hierarchy_triangle_shading, 4 * index + 1)),
                               intBitsToFloat(texelFetch(hierarchy_triangle_shading, 4 * index + 2)));
    return GpuTriangleShading(normal_u, intBitsToFloat(texelFetch(hierarchy_triangle_shading, 4 * index + 3)));
}
// One layout of the nodes for every ray direction, depth first (the lower child first);
// measured against one layout per octant of directions in docs/performance.md.
uniform int hierarchy_node_count; // 0: no object in the hierarchy

// Goes on from `node` to the next leaf the ray enters closer than `limit`: true with the
// leaf's `leaf` word in `leaf` and `node` at the node after it, or false at the end of the
// walk (`node` -1). `step` counts the nodes visited, at most the node count: a walk visits
// each node once at most.
//
// Both walks descend here, in a loop of their own, before they test a leaf's objects
// (Aila and Laine's "while-while"): the lanes of a SIMD group that reach a leaf wait
// until the others reach one too (or the end), then all test their leaves together. Where
// each node's step also tested a leaf, every step of the group ran the leaf loop as soon
// as one lane was at a leaf (docs/performance.md, "The bounding hierarchy").
bool advance_to_leaf(in vec3 origin, in vec3 inv_direction, in float limit, inout int node,
                     inout int step, out int leaf)
{
    bool found = false;
    leaf = 0;
    for (; step < hierarchy_node_count && node >= 0 && !found; ++step) {
        GpuNode n = node_at(node);
        bool inner = ((n.leaf >> 2) & 15) == 0;
        bool entered = bounds_entered(origin, inv_direction, n.lo, n.hi, limit);
        found = entered && !inner;
        leaf = n.leaf;
        node = entered && inner ? node + 1 : n.skip;
    }
    return found;
}

const int LEAF_SPHERES = 0;
const int LEAF_PLANES = 1;
const int LEAF_BOXES = 2;
const int LEAF_TRIANGLES = 3;

// The nearest object along the ray, closer than `nearest`: as next_intersection's
// loops find it (hit_kind 1 sphere, 2 plane, 3 box, 4 triangle), with the hit object's
// data (a triangle's with the barycentric weights of its vertices at the hit).
void hierarchy_nearest(in vec3 origin, in vec3 direction, inout float nearest, inout int hit_kind,
                       inout sphere hit_sphere, inout plane hit_plane, inout GpuBox hit_box, inout int hit_face,
                       inout GpuTriangle hit_triangle, inout vec3 hit_barycentric)
{
    vec3 inv_direction = slab_inverse(direction);
#ifdef HIERARCHY_TRIANGLES
    triangle_ray tr = triangle_ray_setup(direction);
#endif
#ifdef HIERARCHY_SPHERES
    int nearest_sphere = -1; // in leaf order
#endif
    int node = hierarchy_node_count > 0 ? 0 : -1;
    int step = 0;
    int leaf;
    while (advance_to_leaf(origin, inv_direction, nearest, node, step, leaf)) {
        int count = (leaf >> 2) & 15;
        int first = leaf >> 6;
        int kind = leaf & 3;
        for (int k = 0; k < count; ++k) {
            float dist;
#ifdef HIERARCHY_SPHERES
            if (kind == LEAF_SPHERES) {
                sphere s = leaf_sphere_shape(first + k);
                if (line_sphere_intersection(origin, direction, s, dist) && dist < nearest) {
                    nearest = dist;
                    hit_kind = 1;
                    hit_sphere = s;
                    nearest_sphere = first + k;
                }
            }
#endif
#ifdef HIERARCHY_PLANES
            if (kind == LEAF_PLANES) {
                GpuPlane g = leaf_plane_at(first + k);
                plane p = plane(g.point_material.xyz, g.normal.xyz, g.width.xyz, g.height.xyz, int(g.point_material.w));
                if (line_plane_intersection(origin, direction, p, dist) && dist < nearest) {
                    nearest = dist;
                    hit_kind = 2;
                    hit_plane = p;
                    VIEW_RECORD_OBJECT(SPHERE_COUNT + int(g.width.w));
                }
            }
#endif
#ifdef HIERARCHY_BOXES
            if (kind == LEAF_BOXES) {
                GpuBox b = leaf_box_at(first + k);
                int face;
                if (line_box_intersection(origin, inv_direction, b.min_material.xyz, b.max.xyz, dist, face)
                    && dist < nearest) {
                    nearest = dist;
                    hit_kind = 3;
                    hit_box = b;
                    hit_face = face;
                    VIEW_RECORD_OBJECT(SPHERE_COUNT + PLANE_COUNT + int(b.max.w));
                }
            }
#endif
#ifdef HIERARCHY_TRIANGLES
            if (kind == LEAF_TRIANGLES) {
                GpuTriangle g = leaf_triangle_at(first + k);
                vec3 barycentric;
                if (line_triangle_intersection(origin, tr, g.a, g.b, g.c, dist, barycentric) && dist < nearest) {
                    nearest = dist;
                    hit_kind = 4;
                    hit_triangle = g;
                    hit_barycentric = barycentric;
                    VIEW_RECORD_OBJECT(g.object);
                }
            }
#endif
        }
    }
    loop_cut = loop_cut || node >= 0;
#ifdef HIERARCHY_SPHERES
    if (hit_kind == 1 && nearest_sphere >= 0) {
        ivec4 material_index = leaf_sphere_material_index(nearest_sphere);
        hit_sphere.mat = material_index.x;
        VIEW_RECORD_OBJECT(material_index.y);
    }
#endif
}

// The design document's light_intersection through the hierarchy: any object between
// origin and light_distance; the walk ends at the first one found.
bool hierarchy_blocked(in vec3 origin, in vec3 direction, in float light_distance)
{
    vec3 inv_direction = slab_inverse(direction);
#ifdef HIERARCHY_TRIANGLES
    triangle_ray tr = triangle_ray_setup(direction);
#endif
    bool blocked = false;
    int node = hierarchy_node_count > 0 ? 0 : -1;
    int step = 0;
    int leaf;
    while (!blocked && advance_to_leaf(origin, inv_direction, light_distance, node, step, leaf)) {
        int count = (leaf >> 2) & 15;
        int first = leaf >> 6;
        int kind = leaf & 3;
        for (int k = 0; k < count; ++k) {
            float dist;
            bool hit = false;
#ifdef HIERARCHY_SPHERES
            if (kind == LEAF_SPHERES) {
                hit = line_sphere_intersection(origin, direction, leaf_sphere_shape(first + k), dist);
            }
#endif
#ifdef HIERARCHY_PLANES
            if (kind == LEAF_PLANES) {
                GpuPlane g = leaf_plane_at(first + k);
                hit = line_plane_intersection(origin, direction,
                                              plane(g.point_material.xyz, g.normal.xyz, g.width.xyz, g.height.xyz, 0), dist);
            }
#endif
#ifdef HIERARCHY_BOXES
            if (kind == LEAF_BOXES) {
                GpuBox b = leaf_box_at(first + k);
                int face;
                hit = line_box_intersection(origin, inv_direction, b.min_material.xyz, b.max.xyz, dist, face);
            }
#endif
#ifdef HIERARCHY_TRIANGLES
            if (kind == LEAF_TRIANGLES) {
                GpuTriangle g = leaf_triangle_at(first + k);
                vec3 barycentric;
                hit = line_triangle_intersection(origin, tr, g.a, g.b, g.c, dist, barycentric);
            }
#endif
            blocked = blocked || (hit && dist < light_distance);
        }
    }
    loop_cut = loop_cut || (!blocked && node >= 0);
    return blocked;
}
#endif // FEATURE_HIERARCHY
