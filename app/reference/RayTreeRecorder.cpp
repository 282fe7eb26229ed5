#include "reference/RayTreeRecorder.h"

#include "reference/PixelTracer.h"

#include <glm/geometric.hpp>

#include <stdexcept>
#include <string>

namespace rt::reference {

RayTreeRecorder::RayTreeRecorder(const SceneIntersector &intersector)
    : m_intersector(intersector)
{
}

RayRecord &RayTreeRecorder::append(const QueuedRay &ray, RayKind kind, int parent)
{
    RayRecord record;
    record.index = static_cast<int>(m_rays.size());
    record.parent = parent;
    record.sample = m_sample;
    record.kind = kind;
    record.depth = ray.depth;
    record.power = ray.power;
    record.origin = ray.ray.origin;
    record.direction = ray.ray.direction;
    m_rays.push_back(record);
    return m_rays.back();
}

void RayTreeRecorder::sampleStarted(int sample)
{
    m_sample = sample;
    m_current = -1;
    m_waiting.clear();
}

void RayTreeRecorder::rayQueued(const QueuedRay &ray, RayKind kind)
{
    m_waiting.push_back({ray, kind, m_current});
}

void RayTreeRecorder::rayDropped(const QueuedRay &ray, RayKind kind, RayDrop why)
{
    append(ray, kind, m_current).dropped = why;
}

void RayTreeRecorder::rayTaken(const QueuedRay &ray, const std::optional<SurfaceHit> &hit)
{
    // The tracer's queue and this list are both first in, first out: a mismatch is a bug.
    if (m_waiting.empty() || m_waiting.front().ray.ray.origin != ray.ray.origin
        || m_waiting.front().ray.ray.direction != ray.ray.direction)
        throw std::logic_error("RayTreeRecorder: the ray taken is not the one queued first");
    const Waiting waiting = m_waiting.front();
    m_waiting.pop_front();
    RayRecord &record = append(ray, waiting.kind, waiting.parent);
    m_current = record.index;
    if (!hit)
        return;
    record.end = hit->point;
    record.distance = hit->t;
    record.object = hit->object;
    record.material = hit->material;
    record.entering = glm::dot(ray.ray.direction, hit->normal) < 0.0;
}

void RayTreeRecorder::powerSplit(const PowerSplit &split)
{
    RayRecord &record = m_rays.at(static_cast<std::size_t>(m_current));
    record.split = true;
    record.powerSplit = split;
}

void RayTreeRecorder::shadowRayTested(const Ray &ray, double distance, int light, bool blocked)
{
    const RayRecord &parent = m_rays.at(static_cast<std::size_t>(m_current));
    const QueuedRay shadow {ray, parent.power, parent.depth};
    RayRecord &record = append(shadow, RayKind::Shadow, m_current);
    record.light = light;
    record.blocked = blocked;
    record.end = ray.at(distance);
    record.distance = distance;
    if (!blocked)
        return;
    // Where it was blocked: the nearest surface along it, which blocked() found to lie
    // closer than the light.
    const std::optional<SurfaceHit> blocker = m_intersector.closestHit(ray);
    if (blocker && blocker->t < distance) {
        record.end = blocker->point;
        record.distance = blocker->t;
        record.object = blocker->object;
        record.material = blocker->material;
    }
}

void RayTreeRecorder::contributionAdded(const glm::dvec3 &contribution)
{
    m_rays.at(static_cast<std::size_t>(m_current)).contribution = contribution;
}

RayTreeTracer::RayTreeTracer(const Scene &scene, int width, int height, const Effects &effects)
    : m_scene(scene)
    , m_intersector(scene)
    , m_camera(scene.camera, width, height)
    , m_effects(effects)
    , m_width(width)
    , m_height(height)
{
}

RayTree RayTreeTracer::trace(int x, int y) const
{
    if (x < 0 || y < 0 || x >= m_width || y >= m_height)
        throw std::invalid_argument("pixel " + std::to_string(x) + "," + std::to_string(y) + " is outside the "
            + std::to_string(m_width) + "x" + std::to_string(m_height) + " image");
    PixelTracer tracer(m_scene, m_intersector, m_camera, m_effects);
    RayTreeRecorder recorder(m_intersector);
    tracer.setObserver(&recorder);
    RayTree tree;
    tree.pixelX = x;
    tree.pixelY = y;
    tree.width = m_width;
    tree.height = m_height;
    tree.samples = m_scene.render.samplesPerPixel;
    tree.value = tracer.pixel(x, y);
    tree.rays = recorder.rays();
    return tree;
}

} // namespace rt::reference
