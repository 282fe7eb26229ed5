#include "motion/SceneAtTime.h"

#include "motion/BallPhysics.h"

#include <cmath>
#include <stdexcept>

namespace rt::motion {

namespace {

// The bouncing sphere's centre at time t. BallPhysics measures heights of the centre
// above a floor at y = 0; the scene's floor is at bounce.floor.
glm::dvec3 bouncedCenter(const Sphere &sphere, const Bounce &bounce, double t)
{
    BallPhysics ball(
        {sphere.radius, bounce.gravity, bounce.restitution}, sphere.center.y - bounce.floor, bounce.velocity);
    ball.advance(t);
    return {sphere.center.x, bounce.floor + ball.height(), sphere.center.z};
}

} // namespace

bool hasMotion(const Scene &scene)
{
    return !scene.motions.empty();
}

std::vector<int> movingSpheres(const Scene &scene)
{
    std::vector<int> moving;
    for (const SphereMotion &motion : scene.motions)
        moving.push_back(motion.sphere);
    return moving;
}

std::vector<Sphere> spheresAtTime(const Scene &scene, double t)
{
    if (!(t >= 0.0) || !std::isfinite(t))
        throw std::invalid_argument("a scene's time must be finite and >= 0");
    std::vector<Sphere> spheres = scene.spheres;
    for (const SphereMotion &motion : scene.motions) {
        Sphere &sphere = spheres.at(static_cast<std::size_t>(motion.sphere));
        sphere.center = bouncedCenter(sphere, motion.bounce, t);
    }
    return spheres;
}

Scene sceneAtTime(const Scene &scene, double t)
{
    Scene placed = scene;
    placed.spheres = spheresAtTime(scene, t);
    return placed;
}

} // namespace rt::motion
