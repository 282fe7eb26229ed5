// What the ray queue does with one pixel's rays, told as it happens: the hook through which
// RayTreeRecorder writes down a pixel's ray tree from the very loop that traces the pixel.
//
// PixelTracer calls an observer, when it has one, at each step of the queue of design
// document §5.7: a ray queued or dropped, a ray taken from the head and what it met, the
// split of its power at a mirror or dielectric, each shadow ray of its local term, and
// what it added to the pixel. The calls change nothing the tracer computes.
#pragma once

#include "reference/RayQueue.h"
#include "reference/SceneIntersector.h"

#include <glm/vec3.hpp>

#include <optional>

namespace rt::reference {

enum class RayKind { Primary, Reflected, Refracted, Shadow };

// Why a spawned ray was not queued (docs/scene-format.md, render: the queue's three rules),
// in the order the tracer asks: deeper than max_depth, below min_power, no room.
enum class RayDrop { None, TooDeep, TooWeak, QueueFull };

// How a hit handed its power q = p (1 - phong_factor) on: a mirror all of it to the
// reflected ray; a dielectric kr to it and 1 - kr to the refracted ray, or all of it
// reflected when there is no refracted ray (total internal reflection).
struct PowerSplit {
    double kr = 1.0;
    bool dielectric = false;
    bool totalInternalReflection = false;
};

class RayObserver {
public:
    virtual ~RayObserver() = default;

    // Sample `sample` of the pixel starts; its primary ray is queued next.
    virtual void sampleStarted(int sample) = 0;
    // A ray entered the queue at its tail: the sample's primary ray, or a ray the hit of the
    // ray being traced spawned.
    virtual void rayQueued(const QueuedRay &ray, RayKind kind) = 0;
    // A ray the hit of the ray being traced spawned, not queued, and why.
    virtual void rayDropped(const QueuedRay &ray, RayKind kind, RayDrop why) = 0;
    // The ray at the queue's head was taken and traced: the surface it met, or none (sky).
    virtual void rayTaken(const QueuedRay &ray, const std::optional<SurfaceHit> &hit) = 0;
    // The hit of the ray being traced splits its power (it spawns rays).
    virtual void powerSplit(const PowerSplit &split) = 0;
    // A shadow ray of the local term at the hit of the ray being traced, toward `light`
    // (an index into Scene::lights), over `distance`; blocked or not.
    virtual void shadowRayTested(const Ray &ray, double distance, int light, bool blocked) = 0;
    // What the ray being traced added to its sample's colour (local term or sky).
    virtual void contributionAdded(const glm::dvec3 &contribution) = 0;
};

} // namespace rt::reference
