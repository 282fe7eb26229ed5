#include "motion/BallPhysics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rt::motion {

namespace {

// Below this launch speed the ball is at rest: its next hop would be under
// v^2 / 2g = 5e-14 m high and 2e-7 s long, and with restitution < 1 infinitely many
// such hops follow (the geometric series of bounce times converges), which no event
// loop could step through.
constexpr double restSpeed = 1e-6;

void checkRestitution(double restitution)
{
    if (!(restitution >= 0.0 && restitution <= 1.0))
        throw std::invalid_argument("restitution must be in [0, 1]");
}

} // namespace

BallPhysics::BallPhysics(const BallParams &params, double height, double velocity)
    : m_params(params)
{
    if (!(params.radius > 0.0) || !(params.gravity > 0.0))
        throw std::invalid_argument("ball radius and gravity must be positive");
    checkRestitution(params.restitution);
    if (!(height >= params.radius) || !std::isfinite(height) || !std::isfinite(velocity))
        throw std::invalid_argument("the ball must start on or above the floor");

    // The parabola through (height, velocity) meets the floor at speed
    // s = sqrt(v^2 + 2 g (h - r)) at time (v + s) / g; it left the floor at that speed
    // one flight time 2 s / g earlier.
    const double g = params.gravity;
    const double impactSpeed = std::sqrt(velocity * velocity + 2.0 * g * (height - params.radius));
    m_launchSpeed = impactSpeed;
    m_launchTime = (velocity + impactSpeed) / g - 2.0 * impactSpeed / g;
    m_atRest = impactSpeed < restSpeed;
}

void BallPhysics::advance(double dt)
{
    if (!(dt >= 0.0))
        throw std::invalid_argument("time steps must be non-negative");
    const double end = m_time + dt;
    // With restitution 1 every flight is the same: whole flights up to `end` are
    // skipped in one multiplication, which keeps a long frame cheap and the bounce times
    // free of a sum's accumulated rounding.
    if (m_params.restitution == 1.0 && !m_atRest) {
        const double flights = std::floor((end - m_launchTime) / flightTime());
        if (flights > 0.0) {
            m_launchTime += flights * flightTime();
            m_bounces += static_cast<long long>(flights);
        }
    }
    // Bounce events up to `end`, each at the exact time the flight returns to the floor
    // (for restitution 1, at most the one flight that rounding left).
    while (!m_atRest && m_launchTime + flightTime() <= end) {
        m_launchTime += flightTime();
        m_launchSpeed *= m_params.restitution;
        ++m_bounces;
        m_atRest = m_launchSpeed < restSpeed;
    }
    m_time = end;
}

void BallPhysics::setRestitution(double restitution)
{
    checkRestitution(restitution);
    m_params.restitution = restitution;
}

double BallPhysics::height() const
{
    if (m_atRest)
        return m_params.radius;
    // h = r + w tau - g tau^2 / 2, factored as tau (w - g tau / 2): non-negative for
    // 0 <= tau <= 2 w / g; the max() keeps rounding at the flight's end from putting the
    // ball a hair below the floor.
    const double tau = m_time - m_launchTime;
    return m_params.radius + std::max(0.0, tau * (m_launchSpeed - 0.5 * m_params.gravity * tau));
}

double BallPhysics::velocity() const
{
    if (m_atRest)
        return 0.0;
    return m_launchSpeed - m_params.gravity * (m_time - m_launchTime);
}

} // namespace rt::motion
