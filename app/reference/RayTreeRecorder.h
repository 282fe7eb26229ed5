// RayTreeRecorder: the RayObserver that writes a pixel's RayTree down as PixelTracer
// traces it, and RayTreeTracer, which traces pixels with one.
//
// The recorder keeps its own first-in first-out list of the rays queued and not yet taken,
// beside the tracer's RayQueue: both take in the same order, so a ray taken from the head
// is matched with the hit that queued it (its parent) without the queue knowing of trees.
#pragma once

#include "reference/CameraRays.h"
#include "reference/RayTree.h"
#include "reference/SceneIntersector.h"
#include "scene/Effects.h"
#include "scene/Scene.h"

#include <deque>

namespace rt::reference {

class RayTreeRecorder : public RayObserver {
public:
    // intersector: the tracer's, asked once more for where a blocked shadow ray is blocked.
    explicit RayTreeRecorder(const SceneIntersector &intersector);

    void sampleStarted(int sample) override;
    void rayQueued(const QueuedRay &ray, RayKind kind) override;
    void rayDropped(const QueuedRay &ray, RayKind kind, RayDrop why) override;
    void rayTaken(const QueuedRay &ray, const std::optional<SurfaceHit> &hit) override;
    void powerSplit(const PowerSplit &split) override;
    void shadowRayTested(const Ray &ray, double distance, int light, bool blocked) override;
    void contributionAdded(const glm::dvec3 &contribution) override;

    // The rays recorded so far, in the order the tracer met them.
    const std::vector<RayRecord> &rays() const { return m_rays; }

private:
    struct Waiting {
        QueuedRay ray;
        RayKind kind;
        int parent;
    };
    RayRecord &append(const QueuedRay &ray, RayKind kind, int parent);

    const SceneIntersector &m_intersector;
    std::vector<RayRecord> m_rays;
    std::deque<Waiting> m_waiting; // queued, not yet taken: the tracer's queue, mirrored
    int m_sample = 0;
    int m_current = -1; // the row of the ray being traced; -1 before a sample's first
};

// Traces pixels of a width x height image of scene one at a time, each with a recorder:
// the reference's own PixelTracer with `effects` switched off (scene/Effects.h). The scene
// must outlive it; building it builds the scene's intersector (its hierarchy) once.
class RayTreeTracer {
public:
    RayTreeTracer(const Scene &scene, int width, int height, const Effects &effects = {});

    // The tree of pixel (x, y), j counted from the top row; throws std::invalid_argument
    // for a pixel outside the image.
    RayTree trace(int x, int y) const;

private:
    const Scene &m_scene;
    SceneIntersector m_intersector;
    CameraRays m_camera;
    Effects m_effects;
    int m_width, m_height;
};

} // namespace rt::reference
