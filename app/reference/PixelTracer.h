// Light transport of one pixel: the contract's ray queue, local term and skybox.
//
// docs/scene-format.md, "Materials", and docs/tracing-conventions.md, "Light transport":
// every ray carries a power (the primary ray 1); a hit adds the local term where
// phong_factor > 0 and hands q = p (1 - phong_factor) on to a mirror ray (eta 0) or to a
// reflected and a refracted ray (eta > 0, Fresnel kr); a ray that meets nothing adds
// p skybox(direction). Rays are traced breadth-first through a queue of queue_size
// entries (design document §5.7).
#pragma once

#include "reference/CameraRays.h"
#include "reference/RayObserver.h"
#include "reference/RayQueue.h"
#include "reference/ReferenceTracer.h"
#include "reference/SceneIntersector.h"
#include "scene/Effects.h"

namespace rt::reference {

// The rays one pixel cost (the heatmap view, docs/views.md): queue rays are the primary
// rays and every reflected or refracted ray taken from the queue; shadow rays one per
// light sample tested. Both summed over the pixel's samples.
struct PixelCost {
    int queueRays = 0;
    int shadowRays = 0;
};

// One per worker thread: the queue's storage is reused from pixel to pixel, and the
// statistics add up over the pixels the worker traced.
class PixelTracer {
public:
    // effects: what is switched off (scene/Effects.h says what "off" means).
    PixelTracer(
        const Scene &scene, const SceneIntersector &intersector, const CameraRays &camera, const Effects &effects = {});

    // The mean of the pixel's samples_per_pixel samples, linear RGB.
    glm::dvec3 pixel(int i, int j);

    // What the last pixel() call cost.
    const PixelCost &lastPixelCost() const { return m_pixelCost; }

    // The first surface the ray through the pixel's centre meets (the normals, depth and
    // object-id views), or nothing.
    std::optional<SurfaceHit> primaryHit(int i, int j) const;

    const ReferenceStats &stats() const { return m_stats; }

    // Tells observer every step of the queue from now on (nullptr: nobody); the observer
    // must outlive the calls. Only pixel() calls it.
    void setObserver(RayObserver *observer) { m_observer = observer; }

private:
    // A hit's two normals turned against the arriving ray (SurfaceHit: normal, shadingNormal).
    struct Facing {
        glm::dvec3 geometric; // what spawned rays are offset along
        glm::dvec3 shading; // what the local term, reflection and refraction use
    };

    glm::dvec3 traceSample(const Ray &primary);
    glm::dvec3 shadeHit(const QueuedRay &arriving, const SurfaceHit &hit);
    void spawnRays(const QueuedRay &arriving, const SurfaceHit &hit, const Material &material, bool entering,
        const Facing &facing);
    void enqueue(const QueuedRay &ray, RayKind kind);
    double lightVisibility(const Light &light, const SurfaceHit &hit, const glm::dvec3 &facingGeometric);

    const Scene &m_scene;
    const SceneIntersector &m_intersector;
    const CameraRays &m_camera;
    const Effects m_effects;
    RayQueue m_queue;
    ReferenceStats m_stats;
    PixelCost m_pixelCost;
    RayObserver *m_observer = nullptr;
};

} // namespace rt::reference
