// The SkyBox class of the design document §3.2 (5): six 2D face textures around the
// camera, drawn before everything else so the scene stands in front of them.
//
// The faces come from skyboxes/<name>/{px,nx,py,ny,pz,nz}.* through the project's one
// skybox loader (OpenImageIO reads BMP, PNG, ...), which replaces the document's
// createTexture2DFromBMP / loadFileContent / decodeBMP. Each face is textured by
// OpenGL's cube-map rule (OpenGL 4.6 table 8.19, the rule the tracers and the skybox
// generator use), so looking along a direction d shows the texel a cube map would.
#pragma once

#include "FixedFunctionGl.h"

#include "glcore/GlObjects.h"
#include "skybox/CubeMap.h"

#include <array>
#include <string>

namespace rt::bounce {

// m_textures' order, the document's: front, back, left, right, top, bottom. The camera
// looks along -Z with +Y up and +X to the right, so front is the -Z face (nz), back +Z
// (pz), left -X (nx), right +X (px), top +Y (py), bottom -Y (ny). Values are indices
// into CubeMap::faces.
constexpr std::array<int, 6> skyBoxFaceOrder = {5, 4, 1, 0, 2, 3};

class SkyBox {
public:
    SkyBox() = default;
    SkyBox(const SkyBox &) = delete;
    SkyBox &operator=(const SkyBox &) = delete;

    // Reads the six faces of `folder` and makes their textures, replacing any earlier
    // ones; the context must be current. Throws ImageError (a face is missing or bad)
    // or GlError (an upload failed).
    void init(const FixedFunctionGl &gl, const std::string &folder);

    // Draws the six faces as a cube of half-size 1 around the eye, with the current
    // projection and modelview (the camera's rotation only: the sky is infinitely far).
    // Leaves depth writes, depth test and lighting off, 2D texturing off.
    void draw() const;

    // Deletes the textures; the context must be current.
    void release();

    bool loaded() const { return m_gl != nullptr; }
    const std::string &folder() const { return m_folder; }

protected:
    // Uploads one face as 8-bit RGBA, top row first, so texture t = 0 is the top row as
    // the cube-map rule wants it.
    GlTexture createTexture2D(const Image &face);

private:
    const FixedFunctionGl *m_gl = nullptr;
    std::string m_folder;
    std::array<GlTexture, 6> m_textures; // front, back, left, right, top, bottom (skyBoxFaceOrder)
};

} // namespace rt::bounce
