// Where everything in the bounce scene is and what it is made of: the numbers the
// drawing code uses and the tests check the pictures against. Units are metres and
// seconds; +Y is up, the floor is the plane y = 0.
#pragma once

#include <glm/trigonometric.hpp>
#include <glm/vec3.hpp>

#include <cmath>

namespace rt::bounce::layout {

// The camera: in front of the ball and above it, looking down at the floor so the
// reflection under the ball is in view, with the sky behind.
inline const glm::vec3 eye {0.0f, 3.5f, 9.0f};
inline const glm::vec3 target {0.0f, 0.6f, 0.0f};
inline const glm::vec3 up {0.0f, 1.0f, 0.0f};
constexpr float fovyDegrees = 45.0f;
constexpr float zNear = 0.1f;
constexpr float zFar = 100.0f;

// The floor: the square |x| <= floorHalfSize, |z| <= floorHalfSize at y = 0, translucent
// with alpha 0.5 (design document §3.1). Tessellated because fixed-function lighting
// is per vertex: one big quad would not show the light's bright spot.
constexpr float floorHalfSize = 4.0f;
constexpr int floorTiles = 32;
constexpr float floorAmbient[4] = {0.30f, 0.42f, 0.75f, 0.5f};
constexpr float floorDiffuse[4] = {0.30f, 0.42f, 0.75f, 0.5f};

// The planar shadow: black at this alpha over the floor.
constexpr float shadowAlpha = 0.5f;

// The ball: dropped from rest with its centre at dropHeight at time 0.
constexpr double ballRadius = 0.5;
constexpr double dropHeight = 2.0;
constexpr double gravity = 9.81;
// Restitution 1 bounces to the same height forever (the document's demo); key e
// switches to this one and back.
constexpr double dampedRestitution = 0.8;
// The mesh's u and v steps: fine enough that per-vertex (Gouraud) specular highlights
// with the tables' exponents up to 100 keep most of their peak.
constexpr int ballUSteps = 128;
constexpr int ballVSteps = 64;

// The light: a point light on a circle around the ball's vertical, drawn as a small
// white ball. Its height is above the ball's highest point, because a planar
// projection from a point light only makes a shadow of what is below the light.
constexpr float lightCircleRadius = 2.5f;
constexpr float lightHeight = 3.5f;
constexpr float lightBallRadius = 0.12f;
constexpr int lightUSteps = 24;
constexpr int lightVSteps = 12;
constexpr float lightStepDegrees = 5.0f; // per arrow key press
static_assert(lightHeight > dropHeight + ballRadius, "the light must stay above the ball");

constexpr float globalAmbient[4] = {0.2f, 0.2f, 0.2f, 1.0f}; // OpenGL's default
constexpr float lightAmbient[4] = {0.0f, 0.0f, 0.0f, 1.0f};
constexpr float lightDiffuse[4] = {1.0f, 1.0f, 1.0f, 1.0f};
constexpr float lightSpecular[4] = {1.0f, 1.0f, 1.0f, 1.0f};
// The light's own ball glows white whatever the lighting (§3.1: emission {1, 1, 1}).
constexpr float lightEmission[4] = {1.0f, 1.0f, 1.0f, 1.0f};

// The light at angle tht (degrees): (R, h, 0) turned by tht about +Y, as glRotatef
// turns it, so increasing tht moves a light in front of the ball to the right.
inline glm::vec3 lightPosition(float thtDegrees)
{
    const float a = glm::radians(thtDegrees);
    return {lightCircleRadius * std::cos(a), lightHeight, -lightCircleRadius * std::sin(a)};
}

} // namespace rt::bounce::layout
