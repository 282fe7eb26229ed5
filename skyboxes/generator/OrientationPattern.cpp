#include "generator/OrientationPattern.h"

#include "generator/Angles.h"
#include "generator/BlockGlyphs.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include <array>
#include <cmath>

namespace rt::skygen {

namespace {

// How a viewer at the cube's centre looks at a face: right = forward x up (the scene
// format's right-handed camera), so labels laid out along `right` are not mirrored.
struct FaceView {
    glm::dvec3 forward;
    glm::dvec3 up;
    const char *label;
    glm::dvec3 colour;
    bool side; // one of the four faces around the horizon
};

const std::array<FaceView, 6> faceViews = {{
    {{1, 0, 0}, {0, 1, 0}, "+X", {0.80, 0.16, 0.14}, true},
    {{-1, 0, 0}, {0, 1, 0}, "-X", {0.10, 0.68, 0.74}, true},
    {{0, 1, 0}, {0, 0, 1}, "+Y", {0.62, 0.88, 0.58}, false},
    {{0, -1, 0}, {0, 0, -1}, "-Y", {0.36, 0.08, 0.34}, false},
    {{0, 0, 1}, {0, 1, 0}, "+Z", {0.14, 0.26, 0.84}, true},
    {{0, 0, -1}, {0, 1, 0}, "-Z", {0.86, 0.78, 0.14}, true},
}};

const glm::dvec3 labelWhite(1.0, 1.0, 1.0);
const glm::dvec3 outlineBlack(0.04, 0.04, 0.04);

// The face whose region d lies in: the major axis, ties to X, then Y, then Z.
int faceOf(const glm::dvec3 &d)
{
    const glm::dvec3 a = glm::abs(d);
    if (a.x >= a.y && a.x >= a.z)
        return d.x >= 0.0 ? 0 : 1;
    if (a.y >= a.z)
        return d.y >= 0.0 ? 2 : 3;
    return d.z >= 0.0 ? 4 : 5;
}

// Distance (radians) from `angle` to the nearest multiple of `spacing`.
double offGrid(double angle, double spacing)
{
    return std::abs(angle - spacing * std::round(angle / spacing));
}

// 1 on a grid line, 0 off it, with a one-texel soft edge at 512 texels a face.
double gridLine(const glm::dvec3 &d)
{
    const double halfWidth = 0.0035;
    const double soft = 0.003;
    const double spacing = radians(15.0);
    const double elevation = elevationOf(d);
    // The horizon is drawn thicker: it is where the side faces' "up" is decided.
    const double horizonWidth = std::abs(elevation) < 0.5 * spacing ? 2.0 * halfWidth : halfWidth;
    double line = glm::smoothstep(horizonWidth + soft, horizonWidth, offGrid(elevation, spacing));
    // Meridians stop at the 75-degree circles, where they would crowd together.
    if (std::abs(elevation) < radians(75.0) + halfWidth) {
        const double across = offGrid(azimuthOf(d), spacing) * std::cos(elevation);
        line = std::max(line, glm::smoothstep(halfWidth + soft, halfWidth, across));
    }
    return line;
}

// An upward arrow above the label on the side faces, in the face's view coordinates.
Ink arrowInk(const glm::dvec2 &g)
{
    const double outline = 0.03;
    auto inside = [&g](double grow) {
        const bool shaft = std::abs(g.x) < 0.07 + grow && g.y > 0.22 - grow && g.y < 0.62;
        // Head: a triangle from a base 0.48 wide at y = 0.6 to its tip at y = 0.9.
        const bool head = g.y > 0.6 - grow && g.y < 0.9 + 2.0 * grow
            && std::abs(g.x) < 0.24 * (0.9 + 2.0 * grow - g.y) / 0.3 + grow;
        return shaft || head;
    };
    if (inside(0.0))
        return Ink::Fill;
    return inside(outline) ? Ink::Outline : Ink::None;
}

glm::dvec3 inked(Ink ink, const glm::dvec3 &background)
{
    switch (ink) {
    case Ink::Fill:
        return labelWhite;
    case Ink::Outline:
        return outlineBlack;
    case Ink::None:
        break;
    }
    return background;
}

} // namespace

glm::dvec3 orientationPattern(const glm::dvec3 &direction)
{
    const FaceView &view = faceViews[static_cast<std::size_t>(faceOf(direction))];
    const glm::dvec3 right = glm::cross(view.forward, view.up);
    const double depth = glm::dot(direction, view.forward);
    const glm::dvec2 g(glm::dot(direction, right) / depth, glm::dot(direction, view.up) / depth);

    glm::dvec3 colour = view.colour;
    if (view.side)
        colour *= 0.8 + 0.35 * direction.y; // brighter toward +Y
    colour = glm::mix(colour, colour * 0.45, gridLine(direction));

    const double labelY = view.side ? -0.3 : 0.0;
    const double cell = view.side ? 0.085 : 0.1;
    const Ink label = blockTextInk(view.label, g - glm::dvec2(0.0, labelY), cell, 0.03);
    if (label != Ink::None)
        return inked(label, colour);
    return view.side ? inked(arrowInk(g), colour) : colour;
}

} // namespace rt::skygen
