#include "SkyBox.h"

#include "skybox/SkyboxLoader.h"

#include <glm/vec3.hpp>

#include <cmath>
#include <cstddef>
#include <vector>

namespace rt::bounce {

namespace {

// Larger faces than this are refused by the loader: 4096 is within every GL's
// GL_MAX_TEXTURE_SIZE and far beyond what a window shows.
constexpr int maxFaceSide = 4096;

// The direction that OpenGL's cube-map lookup sends to (s, t) of `face` (faces in the
// order +X -X +Y -Y +Z -Z): table 8.19 solved for the direction, with sc = 2s - 1,
// tc = 2t - 1 and |ma| = 1.
glm::vec3 faceDirection(int face, float s, float t)
{
    const float sc = 2.0f * s - 1.0f;
    const float tc = 2.0f * t - 1.0f;
    switch (face) {
    case 0:
        return {1.0f, -tc, -sc};
    case 1:
        return {-1.0f, -tc, sc};
    case 2:
        return {sc, 1.0f, tc};
    case 3:
        return {sc, -1.0f, -tc};
    case 4:
        return {sc, -tc, 1.0f};
    default:
        return {-sc, -tc, -1.0f};
    }
}

constexpr std::array<std::array<float, 2>, 4> faceCorners = {{{0.0f, 0.0f}, {0.0f, 1.0f}, {1.0f, 1.0f}, {1.0f, 0.0f}}};

} // namespace

void SkyBox::init(const FixedFunctionGl &gl, const std::string &folder)
{
    const CubeMap cube = loadCubeMap(folder, maxFaceSide);
    release();
    m_gl = &gl;
    m_folder = folder;
    for (std::size_t slot = 0; slot < skyBoxFaceOrder.size(); ++slot)
        m_textures[slot] = createTexture2D(cube.faces[skyBoxFaceOrder[slot]]);
}

GlTexture SkyBox::createTexture2D(const Image &face)
{
    std::vector<unsigned char> bytes(face.pixels.size());
    for (std::size_t i = 0; i < bytes.size(); ++i) {
        const float v = face.pixels[i];
        const float clamped = v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
        bytes[i] = static_cast<unsigned char>(std::lround(clamped * 255.0f));
    }
    GlTexture texture(*m_gl);
    m_gl->glBindTexture(GL_TEXTURE_2D, texture.name());
    m_gl->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    m_gl->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    // Clamped: a face's bilinear filter must not wrap around to its opposite edge.
    m_gl->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    m_gl->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    m_gl->glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    m_gl->glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, face.width, face.height, 0, GL_RGB, GL_UNSIGNED_BYTE, bytes.data());
    m_gl->glBindTexture(GL_TEXTURE_2D, 0);
    m_gl->check("uploading a skybox face");
    return texture;
}

void SkyBox::draw() const
{
    if (!m_gl)
        return;
    const FixedFunctionGl &gl = *m_gl;
    gl.glDisable(GL_LIGHTING);
    gl.glDisable(GL_DEPTH_TEST);
    gl.glDepthMask(GL_FALSE);
    gl.glEnable(GL_TEXTURE_2D);
    gl.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    for (std::size_t slot = 0; slot < skyBoxFaceOrder.size(); ++slot) {
        const int face = skyBoxFaceOrder[slot];
        gl.glBindTexture(GL_TEXTURE_2D, m_textures[slot].name());
        // The face's corners at (s, t) in {0, 1}^2: the cube's corners, textured by the
        // cube-map rule. (s, t) is affine on the face's plane, so GL's perspective-correct
        // interpolation reproduces the rule at every pixel.
        gl.glBegin(GL_QUADS);
        for (const auto &[s, t] : faceCorners) {
            const glm::vec3 corner = faceDirection(face, s, t);
            gl.glTexCoord2f(s, t);
            gl.glVertex3f(corner.x, corner.y, corner.z);
        }
        gl.glEnd();
    }
    gl.glBindTexture(GL_TEXTURE_2D, 0);
    gl.glDisable(GL_TEXTURE_2D);
}

void SkyBox::release()
{
    if (!m_gl)
        return;
    for (GlTexture &texture : m_textures)
        texture.reset();
    m_gl = nullptr;
    m_folder.clear();
}

} // namespace rt::bounce
