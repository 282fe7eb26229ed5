#include "reference/ReferenceTracer.h"

#include "reference/CameraRays.h"
#include "reference/PixelTracer.h"
#include "reference/SceneIntersector.h"

#include <algorithm>
#include <atomic>
#include <functional>
#include <thread>
#include <vector>

namespace rt {

namespace {

using reference::PixelTracer;
using PixelValue = std::function<glm::dvec3(PixelTracer &, int, int)>;

// Fills every pixel with value(tracer, i, j) on `threads` workers, one PixelTracer each.
Image traceRows(const Scene &scene, const Effects &effects, int width, int height, int threads, const PixelValue &value,
    ReferenceStats *stats)
{
    using namespace reference;
    Image image(width, height);
    if (image.empty())
        return image;

    // Worker count: as asked, all cores for 0, never more workers than rows.
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    const int workers = std::clamp(threads > 0 ? threads : static_cast<int>(cores), 1, height);

    // Rows are handed out one at a time; each pixel is traced on its own, so which worker
    // takes a row changes nothing in the image, and the statistics are sums and a maximum.
    const SceneIntersector intersector(scene);
    const CameraRays camera(scene.camera, width, height);
    std::atomic<int> nextRow {0};
    std::vector<ReferenceStats> workerStats(static_cast<std::size_t>(workers));
    const auto work = [&](ReferenceStats &out) {
        PixelTracer tracer(scene, intersector, camera, effects);
        for (int j = nextRow++; j < height; j = nextRow++)
            for (int i = 0; i < width; ++i)
                image.set(i, j, glm::vec3(value(tracer, i, j)));
        out = tracer.stats();
    };
    std::vector<std::thread> pool;
    for (int w = 1; w < workers; ++w)
        pool.emplace_back(work, std::ref(workerStats[static_cast<std::size_t>(w)]));
    work(workerStats[0]);
    for (std::thread &t : pool)
        t.join();

    if (stats) {
        *stats = {};
        for (const ReferenceStats &s : workerStats) {
            stats->raysTraced += s.raysTraced;
            stats->raysDropped += s.raysDropped;
            stats->maxEnergyError = std::max(stats->maxEnergyError, s.maxEnergyError);
        }
    }
    return image;
}

// A view's value at one pixel: docs/views.md, as scene/FrameView.h sums it up.
glm::dvec3 viewValue(FrameView view, PixelTracer &tracer, int i, int j)
{
    if (view == FrameView::Shaded)
        return tracer.pixel(i, j);
    if (view == FrameView::Heatmap) {
        tracer.pixel(i, j);
        const reference::PixelCost &cost = tracer.lastPixelCost();
        return {cost.queueRays, cost.shadowRays, cost.queueRays + cost.shadowRays};
    }
    const std::optional<reference::SurfaceHit> hit = tracer.primaryHit(i, j);
    if (!hit)
        return glm::dvec3(0.0);
    if (view == FrameView::Normals)
        return hit->normal;
    if (view == FrameView::Depth)
        return glm::dvec3(hit->t);
    return {hit->object + 1, 0.0, 0.0};
}

} // namespace

Image renderReference(const Scene &scene, int width, int height, int threads, ReferenceStats *stats)
{
    return traceRows(
        scene, {}, width, height, threads, [](PixelTracer &tracer, int i, int j) { return tracer.pixel(i, j); }, stats);
}

Image renderReferenceView(
    const Scene &scene, FrameView view, int width, int height, int threads, const Effects &effects)
{
    return traceRows(
        scene, effects, width, height, threads,
        [view](PixelTracer &tracer, int i, int j) { return viewValue(view, tracer, i, j); }, nullptr);
}

} // namespace rt
