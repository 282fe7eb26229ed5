// The bouncing ball's vertical motion: free fall under gravity between bounces, and a
// bounce with a coefficient of restitution when the ball's bottom meets the floor.
//
// Pure C++, no GL: one module shared by bounce_demo and the ray tracer's moving
// scenes (motion/SceneAtTime), so both bounce the same ball. Heights are of the ball's centre above the floor (y = 0),
// so the ball touches the floor at height == radius. The motion is solved exactly, event to event: between bounces the
// ball follows the parabola of its last launch, and each bounce happens at the time that parabola reaches the floor. A
// step of any length therefore gives the same state as many short ones: nothing tunnels through the floor, nothing
// depends on the frame rate.
#pragma once

namespace rt::motion {

struct BallParams {
    double radius = 0.5; // scene units (metres)
    double gravity = 9.81; // m/s^2, downward
    double restitution = 1.0; // rebound speed / impact speed, in [0, 1]; 1 bounces forever
};

class BallPhysics {
public:
    // The ball's centre at `height` (>= params.radius) moving up at `velocity` at time 0.
    // Throws std::invalid_argument for a ball inside the floor, a restitution outside
    // [0, 1] or a gravity or radius that is not positive.
    BallPhysics(const BallParams &params, double height, double velocity = 0.0);

    // Moves the simulation forward by dt >= 0 seconds, through every bounce on the way.
    void advance(double dt);

    // Takes effect at the next bounce; the flight under way keeps its launch speed.
    void setRestitution(double restitution);

    double time() const { return m_time; }
    double height() const;
    double velocity() const;
    long long bounces() const { return m_bounces; }
    bool atRest() const { return m_atRest; }
    const BallParams &params() const { return m_params; }

private:
    double flightTime() const { return 2.0 * m_launchSpeed / m_params.gravity; }

    BallParams m_params;
    double m_time = 0.0;
    // The current flight: it left the floor at m_launchTime with upward speed
    // m_launchSpeed (for the first flight, the time it would have left the floor to be
    // where the ball starts).
    double m_launchTime = 0.0;
    double m_launchSpeed = 0.0;
    long long m_bounces = 0;
    bool m_atRest = false;
};

} // namespace rt::motion
