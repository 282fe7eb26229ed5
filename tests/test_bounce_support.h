// What the bounce demo's render and window tests share, each worked out from first
// principles rather than taken from the demo's code: the camera rebuilt from the
// layout's numbers, the bounce's closed form, OpenGL's fixed-function lighting
// equation, ray-sphere hits, and pixel statistics.
#pragma once

#include "Materials.h"
#include "SceneLayout.h"
#include "support/TestSupport.h"

#include "image/Image.h"
#include "image/ImageFile.h"

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <string>

#include <QString>

namespace rt::bounce::test {

// --- The camera: glm::lookAt and glm::perspective on layout::eye, target, up, fovy.

inline glm::dmat4 cameraMatrix(int width, int height)
{
    const glm::dmat4 projection = glm::perspective(glm::radians(double(layout::fovyDegrees)),
        double(width) / double(height), double(layout::zNear), double(layout::zFar));
    const glm::dmat4 view = glm::lookAt(glm::dvec3(layout::eye), glm::dvec3(layout::target), glm::dvec3(layout::up));
    return projection * view;
}

// Where world point p appears in a width x height image, x to the right and y down in
// pixels, so pixel (i, j) covers [i, i + 1) x [j, j + 1).
inline glm::dvec2 imagePoint(const glm::dvec3 &p, int width, int height)
{
    const glm::dvec4 clip = cameraMatrix(width, height) * glm::dvec4(p, 1.0);
    const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
    return {(ndc.x + 1.0) * 0.5 * width, (1.0 - ndc.y) * 0.5 * height};
}

// The unit direction from the eye through image point (x, y).
inline glm::dvec3 pixelDirection(double x, double y, int width, int height)
{
    const glm::dmat4 inverse = glm::inverse(cameraMatrix(width, height));
    const glm::dvec2 ndc(2.0 * x / width - 1.0, 1.0 - 2.0 * y / height);
    const glm::dvec4 farPoint = inverse * glm::dvec4(ndc, 1.0, 1.0);
    return glm::normalize(glm::dvec3(farPoint) / farPoint.w - glm::dvec3(layout::eye));
}

// The radius in pixels of a sphere's image whose centre is `distance` from the eye
// (near the image centre: the cone's half-angle asin(r / d) through the focal length).
inline double imageRadius(double radius, double distance, int height)
{
    const double focal = 0.5 * height / std::tan(glm::radians(double(layout::fovyDegrees)) / 2.0);
    return focal * std::tan(std::asin(radius / distance));
}

// --- The ball: dropped from rest at layout::dropHeight and bouncing with restitution 1
// repeats its fall with period 2 sqrt(2 (H - r) / g), at the top at t = k * period.
inline double endlessBallHeight(double t)
{
    const double fall = std::sqrt(2.0 * (layout::dropHeight - layout::ballRadius) / layout::gravity);
    const double tau = t - 2.0 * fall * std::round(t / (2.0 * fall));
    return layout::dropHeight - 0.5 * layout::gravity * tau * tau;
}

inline glm::dvec3 ballCentreAt(double t)
{
    return {0.0, endlessBallHeight(t), 0.0};
}

// The nearest hit t > 0 of origin + t dir (dir unit) with a sphere.
inline std::optional<double> hitSphere(
    const glm::dvec3 &origin, const glm::dvec3 &dir, const glm::dvec3 &centre, double radius)
{
    const glm::dvec3 oc = origin - centre;
    const double b = glm::dot(oc, dir);
    const double c = glm::dot(oc, oc) - radius * radius;
    const double discriminant = b * b - c;
    if (discriminant < 0.0)
        return std::nullopt;
    const double t = -b - std::sqrt(discriminant);
    return t > 0.0 ? std::optional<double>(t) : std::nullopt;
}

// --- OpenGL's lighting equation (OpenGL 2.1 §2.14.1) for material k at world point P
// with unit normal N: one positional light without attenuation or spot, a local
// viewer at the eye, the layout's light colours and the global ambient, clamped.
//   c = e + a_m a_global + a_m a_l + max(N.L, 0) d_m d_l + [N.L > 0] max(N.H, 0)^s s_m s_l
inline glm::dvec3 fixedFunctionColour(int k, const glm::dvec3 &P, const glm::dvec3 &N, const glm::dvec3 &light)
{
    auto rgb = [](const float *v) { return glm::dvec3(v[0], v[1], v[2]); };
    const glm::dvec3 L = glm::normalize(light - P);
    const glm::dvec3 V = glm::normalize(glm::dvec3(layout::eye) - P);
    const glm::dvec3 H = glm::normalize(L + V);
    const double nDotL = glm::dot(N, L);
    glm::dvec3 c = rgb(m_amb[k]) * (rgb(layout::globalAmbient) + rgb(layout::lightAmbient));
    if (nDotL > 0.0) {
        c += nDotL * rgb(m_diff[k]) * rgb(layout::lightDiffuse);
        c += std::pow(std::max(glm::dot(N, H), 0.0), double(m_shinn[k][0])) * rgb(m_spec[k])
            * rgb(layout::lightSpecular);
    }
    return glm::clamp(c, 0.0, 1.0);
}

// The point of a sphere (centre C, radius r) where the mirror direction sends the light
// to the eye: N = normalize(L - P) + normalize(E - P), found by fixed-point iteration.
inline glm::dvec3 highlightPoint(const glm::dvec3 &C, double r, const glm::dvec3 &light)
{
    glm::dvec3 N = glm::normalize(glm::dvec3(layout::eye) - C);
    for (int i = 0; i < 100; ++i) {
        const glm::dvec3 P = C + r * N;
        N = glm::normalize(glm::normalize(light - P) + glm::normalize(glm::dvec3(layout::eye) - P));
    }
    return C + r * N;
}

// --- Pixels.

inline glm::dvec3 pixel(const Image &image, int x, int y)
{
    return glm::dvec3(image.at(x, y));
}
inline glm::dvec3 pixelAt(const Image &image, const glm::dvec2 &p)
{
    return pixel(image, std::clamp(int(std::floor(p.x)), 0, image.width - 1),
        std::clamp(int(std::floor(p.y)), 0, image.height - 1));
}
inline double luminance(const glm::dvec3 &c)
{
    return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
}
inline double chroma(const glm::dvec3 &c)
{
    return std::max({c.r, c.g, c.b}) - std::min({c.r, c.g, c.b});
}
inline bool inImage(const Image &image, const glm::dvec2 &p)
{
    return p.x >= 0.0 && p.y >= 0.0 && p.x < image.width && p.y < image.height;
}

struct PixelSet {
    long long count = 0;
    glm::dvec2 centroid {0.0}; // of pixel centres, in imagePoint()'s coordinates
};

// The pixels for which `belongs(x, y, colour)` holds.
inline PixelSet selectPixels(const Image &image, const std::function<bool(int, int, const glm::dvec3 &)> &belongs)
{
    PixelSet set;
    glm::dvec2 sum(0.0);
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            if (belongs(x, y, pixel(image, x, y))) {
                ++set.count;
                sum += glm::dvec2(x + 0.5, y + 0.5);
            }
        }
    }
    if (set.count > 0)
        set.centroid = sum / double(set.count);
    return set;
}

// Whether image point p lies inside the convex image of the floor square.
inline bool onFloorImage(const glm::dvec2 &p, int width, int height)
{
    const double s = layout::floorHalfSize;
    const glm::dvec2 corners[4] = {imagePoint({-s, 0, -s}, width, height), imagePoint({s, 0, -s}, width, height),
        imagePoint({s, 0, s}, width, height), imagePoint({-s, 0, s}, width, height)};
    int sign = 0;
    for (int i = 0; i < 4; ++i) {
        const glm::dvec2 a = corners[i], b = corners[(i + 1) % 4];
        const double cross = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
        const int s2 = cross > 0.0 ? 1 : -1;
        if (sign == 0)
            sign = s2;
        else if (s2 != sign)
            return false;
    }
    return true;
}

// --- The test skybox: pure green, 204 of 255 (exact in 8 bits), a colour nothing in
// the scene has, so sky, ball and floor can be told apart.
inline const glm::vec3 testSkyColour(0.0f, 0.8f, 0.0f);
inline bool isTestSky(const glm::dvec3 &c)
{
    return glm::length(c - glm::dvec3(testSkyColour)) < 0.02;
}

// The chrome ball's pixels: grey under the white light, within two radii of where the
// camera puts `centre`, not the sky and not the light's own (white) image.
inline PixelSet greyBallPixels(const Image &frame, const glm::dvec3 &centre, const glm::dvec3 &light)
{
    const glm::dvec2 expected = imagePoint(centre, frame.width, frame.height);
    const double radiusPx
        = imageRadius(layout::ballRadius, glm::length(centre - glm::dvec3(layout::eye)), frame.height);
    const glm::dvec2 lightAt = imagePoint(light, frame.width, frame.height);
    const double lightPx
        = imageRadius(layout::lightBallRadius, glm::length(light - glm::dvec3(layout::eye)), frame.height) + 4.0;
    return selectPixels(frame, [&](int x, int y, const glm::dvec3 &c) {
        const glm::dvec2 p(x + 0.5, y + 0.5);
        return glm::length(p - expected) < 2.0 * radiusPx && glm::length(p - lightAt) > lightPx && chroma(c) < 0.04
            && !isTestSky(c);
    });
}

// A ball of material k against OpenGL's lighting equation, pixel by pixel where the
// eye's ray hits the sphere well inside its silhouette (N.V >= 0.5) and away from the
// highlight (N.H <= 0.9, where per-vertex interpolation matters).
struct BodyComparison {
    int count = 0;
    glm::dvec3 meanColour {0.0};
    glm::dvec3 meanError {0.0}; // mean |frame - equation| per channel
};
inline BodyComparison compareBody(const Image &frame, int k, const glm::dvec3 &centre, const glm::dvec3 &light)
{
    const glm::dvec3 eye(layout::eye);
    BodyComparison result;
    for (int y = 0; y < frame.height; ++y) {
        for (int x = 0; x < frame.width; ++x) {
            const glm::dvec3 dir = pixelDirection(x + 0.5, y + 0.5, frame.width, frame.height);
            const auto t = hitSphere(eye, dir, centre, layout::ballRadius);
            if (!t)
                continue;
            const glm::dvec3 P = eye + *t * dir;
            const glm::dvec3 N = glm::normalize(P - centre);
            const glm::dvec3 H = glm::normalize(glm::normalize(light - P) + glm::normalize(eye - P));
            if (glm::dot(N, -dir) < 0.5 || glm::dot(N, H) > 0.9)
                continue;
            result.meanColour += pixel(frame, x, y);
            result.meanError += glm::abs(pixel(frame, x, y) - fixedFunctionColour(k, P, N, light));
            ++result.count;
        }
    }
    if (result.count > 0) {
        result.meanColour /= double(result.count);
        result.meanError /= double(result.count);
    }
    return result;
}

// A test skybox: six one-colour faces, written as PNG into `folder`.
inline void writeSolidSkybox(const std::string &folder, const glm::vec3 &colour)
{
    Image face(8, 8);
    for (int y = 0; y < 8; ++y) {
        for (int x = 0; x < 8; ++x)
            face.set(x, y, colour);
    }
    for (const char *name : {"px", "nx", "py", "ny", "pz", "nz"})
        writeImage(folder + "/" + name + ".png", face);
}

// Saves a frame as <name>.png in the test's output folder, for a person to look at.
inline void keepImage(const Image &image, const QString &name)
{
    writeImage((rt::test::outputDir() + QLatin1Char('/') + name + QStringLiteral(".png")).toStdString(), image);
}

} // namespace rt::bounce::test
