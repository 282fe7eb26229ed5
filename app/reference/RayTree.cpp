#include "reference/RayTree.h"

#include <algorithm>

namespace rt::reference {

glm::dvec3 RayTree::contributionSum() const
{
    // PixelTracer::pixel's order: sum += traceSample(k), each sample's colour from 0 on.
    glm::dvec3 sum(0.0);
    for (int k = 0; k < samples; ++k) {
        glm::dvec3 color(0.0);
        for (const RayRecord &ray : rays)
            if (ray.sample == k && ray.traced() && ray.kind != RayKind::Shadow)
                color += ray.contribution;
        sum += color;
    }
    return sum / static_cast<double>(samples);
}

int RayTree::shadowRayCount() const
{
    return static_cast<int>(
        std::count_if(rays.begin(), rays.end(), [](const RayRecord &r) { return r.kind == RayKind::Shadow; }));
}

int RayTree::droppedCount() const
{
    return static_cast<int>(std::count_if(rays.begin(), rays.end(), [](const RayRecord &r) { return !r.traced(); }));
}

} // namespace rt::reference
