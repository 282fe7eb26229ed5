#include "reference/ReferenceTracer.h"

#include "reference/CameraRays.h"
#include "reference/PixelTracer.h"
#include "reference/SceneIntersector.h"

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace rt {

Image renderReference(const Scene &scene, int width, int height, int threads, ReferenceStats *stats)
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
        PixelTracer tracer(scene, intersector, camera);
        for (int j = nextRow++; j < height; j = nextRow++)
            for (int i = 0; i < width; ++i)
                image.set(i, j, glm::vec3(tracer.pixel(i, j)));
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

} // namespace rt
