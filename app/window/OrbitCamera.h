// The RayWindow's viewpoint: an orbit around a target, kept as yaw, pitch and distance
// so that turning never changes the distance (design document, section 4.2.2:
// "without changing the distance") and zooming never changes the direction.
//
// Pure math, no Qt: the window feeds it mouse pixels, wheel steps and key seconds and
// reads back an rt::Camera for the renderer.
#pragma once

#include "scene/Scene.h"

#include <glm/vec3.hpp>

namespace rt {

class OrbitCamera {
public:
    // Mouse: radians of yaw or pitch per logical pixel (a 628-pixel drag is half a turn).
    static constexpr double radiansPerPixel = 0.005;
    // Pitch stops 5 degrees short of the poles, where yaw would lose its meaning.
    static constexpr double maxPitchDegrees = 85.0;
    // One wheel notch (120 units of QWheelEvent::angleDelta) scales the distance by this.
    static constexpr double wheelStepFactor = 1.1;
    // Zoom eases toward its goal with this time constant, so a notch glides, not jumps.
    static constexpr double zoomTimeConstantSeconds = 0.05;
    // The distance stays within [1/20, 20] times the scene camera's distance.
    static constexpr double zoomRange = 20.0;
    // Keys fly at half the scene camera's distance per second.
    static constexpr double speedPerDistance = 0.5;

    // Takes position, target, up and field of view from the scene's camera; the scene's
    // distance sets the zoom clamp and the flying speed.
    explicit OrbitCamera(const Camera &camera);

    // Turns the viewpoint around the target: yaw about the up axis, pitch toward it,
    // pitch clamped to +-maxPitchDegrees.
    void orbit(double yawRadians, double pitchRadians);
    // A mouse motion of (dx, dy) logical pixels, dragging the scene with it: moving
    // right turns the viewpoint to the left around the target, moving down raises it.
    void orbitByPixels(double dx, double dy);

    // Wheel: positive steps come closer. Sets the goal distance (clamped); advance()
    // moves toward it.
    void zoomBySteps(double steps);

    // Flies viewpoint and target together for the given time at moveSpeed(), so the
    // orbit's centre travels along. direction is in the view's frame: x right, y up (the
    // scene's up), z forward (toward the target); only its direction counts, so two keys
    // held at once do not fly faster than one.
    void fly(const glm::dvec3 &direction, double seconds);

    // Moves the distance toward the zoom goal; returns whether it is still on its way.
    bool advance(double seconds);
    bool isZooming() const { return m_distance != m_goalDistance; }

    Camera camera() const;
    glm::dvec3 position() const;
    const glm::dvec3 &target() const { return m_target; }
    double yaw() const { return m_yaw; }
    double pitch() const { return m_pitch; }
    double distance() const { return m_distance; }
    double goalDistance() const { return m_goalDistance; }
    double minDistance() const { return m_minDistance; }
    double maxDistance() const { return m_maxDistance; }
    double moveSpeed() const { return m_moveSpeed; }

private:
    glm::dvec3 offsetDirection() const; // unit vector from target to position

    glm::dvec3 m_target;
    glm::dvec3 m_up, m_east, m_south; // orthonormal: yaw 0 looks from m_south, yaw 90 from m_east
    double m_fovYDegrees;
    double m_yaw = 0.0, m_pitch = 0.0;
    double m_distance, m_goalDistance;
    double m_minDistance, m_maxDistance;
    double m_moveSpeed;
};

} // namespace rt
