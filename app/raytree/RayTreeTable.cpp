// rayTreeTable: fixed-width columns, so that a class reads the tree down the page.
#include "raytree/RayLabels.h"
#include "raytree/RayTreeReport.h"

#include <cstdio>
#include <sstream>

namespace rt {

namespace {

using reference::RayKind;
using reference::RayRecord;

std::string format(const char *pattern, double value)
{
    char text[64];
    std::snprintf(text, sizeof text, pattern, value);
    return text;
}

std::string colour(const glm::dvec3 &c)
{
    return format("%.6g", c.r) + " " + format("%.6g", c.g) + " " + format("%.6g", c.b);
}

std::string padded(std::string text, std::size_t width)
{
    if (text.size() < width)
        text.append(width - text.size(), ' ');
    return text;
}

std::string paddedLeft(const std::string &text, std::size_t width)
{
    return text.size() < width ? std::string(width - text.size(), ' ') + text : text;
}

// What the ray met: the object and its material, the side; a shadow ray's light or blocker.
std::string metText(const RayRecord &ray, const Scene &scene)
{
    if (!ray.traced())
        return "dropped: " + rayDropName(ray.dropped);
    if (ray.kind == RayKind::Shadow) {
        const std::string light = "light " + std::to_string(ray.light);
        if (!ray.blocked)
            return "reaches " + light;
        return light + " blocked by " + objectLabel(scene, ray.object) + " (" + materialLabel(scene, ray.material)
            + ")";
    }
    if (ray.object < 0)
        return "sky";
    return objectLabel(scene, ray.object) + " (" + materialLabel(scene, ray.material) + "), "
        + (ray.entering ? "entering" : "leaving");
}

// How the hit split the power it handed on.
std::string splitText(const RayRecord &ray)
{
    if (!ray.split)
        return "";
    if (!ray.powerSplit.dielectric)
        return "mirror";
    if (ray.powerSplit.totalInternalReflection)
        return "kr 1 (total internal reflection)";
    return "kr " + format("%.4f", ray.powerSplit.kr) + " kt " + format("%.4f", 1.0 - ray.powerSplit.kr);
}

} // namespace

std::string rayTreeTable(const reference::RayTree &tree, const Scene &scene)
{
    std::ostringstream out;
    out << "pixel " << tree.pixelX << "," << tree.pixelY << " of " << tree.width << "x" << tree.height << ", "
        << tree.samples << (tree.samples == 1 ? " sample" : " samples") << "; max_depth " << scene.render.maxDepth
        << ", queue_size " << scene.render.queueSize << ", min_power " << format("%g", scene.render.minPower) << "\n";
    const bool samples = tree.samples > 1;
    out << "   #  from  " << (samples ? "sample  " : "") << padded("kind", 10) << "depth  " << padded("power", 11)
        << padded("met", 44) << padded("distance", 11) << padded("split", 24) << "contribution (linear RGB)\n";
    for (const RayRecord &ray : tree.rays) {
        out << paddedLeft(std::to_string(ray.index), 4) << "  "
            << paddedLeft(ray.parent < 0 ? "-" : std::to_string(ray.parent), 4) << "  ";
        if (samples)
            out << paddedLeft(std::to_string(ray.sample), 6) << "  ";
        out << padded(rayKindName(ray.kind), 10) << paddedLeft(std::to_string(ray.depth), 5) << "  "
            << padded(format("%.6g", ray.power), 11) << padded(metText(ray, scene), 44)
            << padded(ray.traced() && ray.object >= 0 ? format("%.6g", ray.distance) : "", 11)
            << padded(splitText(ray), 24);
        if (ray.traced() && ray.kind != RayKind::Shadow)
            out << colour(ray.contribution);
        out << "\n";
    }
    out << tree.rays.size() << " rays (" << tree.shadowRayCount() << " shadow, " << tree.droppedCount()
        << " dropped)\n";
    out << "sum of contributions" << (samples ? " / samples" : "") << ": " << colour(tree.contributionSum())
        << "\npixel value (reference): " << colour(tree.value) << "\n";
    return out.str();
}

} // namespace rt
