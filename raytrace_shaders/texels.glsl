// Texel lookups of the tracer: bilinear filtering of the texel buffer, a texture's
// (u, v) and a skybox direction turned into the texels to filter (docs/tracing-conventions.md,
// "Textures" and "Skybox"). Included by glsl.frag and by the shader unit harness (tests),
// so both run this very code. The rules are the CPU reference's (app/reference/
// BilinearFilter.cpp, TextureLookup.cpp, SkyboxLookup.cpp).

// Texels are many: a buffer texture, read by texelFetch through the SIMD texture path,
// where a storage-buffer read at a per-lane index would be a scalar loop
// (docs/performance.md, "How llvmpipe runs this shader").
uniform samplerBuffer texels;

// A bilinear lookup in the texel buffer: a texture's or a skybox face's texels from
// `start`, `size` wide and high, top row first, at texel position `pos` (texel centres at
// half-integers), with repeat or clamp-to-edge addressing.
struct texel_lookup {
    int start;
    ivec2 size;
    vec2 pos;
    bool repeat;
};

vec3 bilinear_texels(in texel_lookup q)
{
    vec2 base = floor(q.pos);
    vec2 w = q.pos - base;
    ivec2 first = ivec2(base);
    ivec2 second = first + 1;
    if (q.repeat) {
        // Wrapped by one period where out of range: ivec2(bvec2) is 1 where true (the
        // integer mix with a bvec2 selector is GLSL 4.50's).
        first += ivec2(lessThan(first, ivec2(0))) * q.size;
        second -= ivec2(greaterThanEqual(second, q.size)) * q.size;
    } else {
        first = clamp(first, ivec2(0), q.size - 1);
        second = clamp(second, ivec2(0), q.size - 1);
    }
    vec3 top = mix(texelFetch(texels, q.start + first.y * q.size.x + first.x).rgb,
        texelFetch(texels, q.start + first.y * q.size.x + second.x).rgb, w.x);
    vec3 bottom = mix(texelFetch(texels, q.start + second.y * q.size.x + first.x).rgb,
        texelFetch(texels, q.start + second.y * q.size.x + second.x).rgb, w.x);
    return mix(top, bottom, w.y);
}


// A texture's texels (offset_size: x its first texel, y its width, z its height) at (u, v).
// Bilinear, texel centres at (x + 0.5)/W, with wrap-around (repeat) addressing, v = 1 the
// image's top row. The coordinates are first brought into [0, 1] by fract (1 itself where
// fract rounds a tiny negative up), so the footprint's first texel is in [-1, size - 1]
// and its second in [0, size]: each wraps with one select (bilinear_texels). (No integer
// %: a scalar division per lane, docs/performance.md; no float modulo: a division per
// texel.)
texel_lookup texture_texels(in ivec4 offset_size, in vec2 uv)
{
    ivec2 size = offset_size.yz;
    return texel_lookup(offset_size.x, size, fract(vec2(uv.x, 1.0 - uv.y)) * vec2(size) - 0.5, true);
}

// The cube map's lookup (GL 4.5 section 8.13, table 8.19) of direction d, faces: x the
// first texel of face 0 (faces in GL_TEXTURE_CUBE_MAP_POSITIVE_X + i order, each side x
// side, top row first), y the side. Done here rather than by a samplerCube: llvmpipe's
// cube sampler cost more than this face choice and four texel fetches. Major axis with
// ties to the earlier axis of the table, bilinear within the face, clamped at its edges,
// t = 0 the face image's top row.
texel_lookup sky_texels(in vec3 d, in ivec2 faces)
{
    vec3 a = abs(d);
    int face;
    float sc, tc, ma;
    if (a.x >= a.y && a.x >= a.z) {
        face = d.x >= 0.0 ? 0 : 1;
        sc = d.x >= 0.0 ? -d.z : d.z;
        tc = -d.y;
        ma = a.x;
    } else if (a.y >= a.z) {
        face = d.y >= 0.0 ? 2 : 3;
        sc = d.x;
        tc = d.y >= 0.0 ? d.z : -d.z;
        ma = a.y;
    } else {
        face = d.z >= 0.0 ? 4 : 5;
        sc = d.z >= 0.0 ? d.x : -d.x;
        tc = -d.y;
        ma = a.z;
    }
    int side = faces.y;
    vec2 pos = vec2(sc / ma + 1.0, tc / ma + 1.0) * 0.5 * float(side) - 0.5;
    return texel_lookup(faces.x + face * side * side, ivec2(side), pos, false);
}
