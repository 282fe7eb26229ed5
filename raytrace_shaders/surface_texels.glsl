// What a ray brings back from texels (texels.glsl's fetches): the texture of the surface
// it hits, at that surface's texture coordinates, or the skybox where it escapes.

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
