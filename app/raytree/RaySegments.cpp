#include "raytree/RaySegments.h"

#include <glm/geometric.hpp>

namespace rt {

std::vector<RaySegment> raySegments(const reference::RayTree &tree, double skyLength)
{
    std::vector<RaySegment> segments;
    for (const reference::RayRecord &ray : tree.rays) {
        if (!ray.traced())
            continue;
        RaySegment segment;
        segment.from = ray.origin;
        segment.kind = ray.kind;
        segment.power = ray.power;
        segment.toSky = ray.reachedSky();
        segment.blocked = ray.blocked;
        segment.to = segment.toSky ? ray.origin + skyLength * ray.direction : ray.end;
        segment.ray = ray.index;
        segments.push_back(segment);
    }
    return segments;
}

double skyLengthFor(const Camera &camera)
{
    return glm::length(camera.target - camera.position) / 3.0;
}

} // namespace rt
