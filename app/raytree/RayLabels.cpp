#include "raytree/RayLabels.h"

namespace rt {

std::string rayKindName(reference::RayKind kind)
{
    switch (kind) {
    case reference::RayKind::Primary:
        return "primary";
    case reference::RayKind::Reflected:
        return "reflected";
    case reference::RayKind::Refracted:
        return "refracted";
    case reference::RayKind::Shadow:
        return "shadow";
    }
    return "?";
}

std::string rayDropName(reference::RayDrop why)
{
    switch (why) {
    case reference::RayDrop::None:
        return "";
    case reference::RayDrop::TooDeep:
        return "too_deep";
    case reference::RayDrop::TooWeak:
        return "below_min_power";
    case reference::RayDrop::QueueFull:
        return "queue_full";
    }
    return "?";
}

std::string objectLabel(const Scene &scene, int object)
{
    // SurfaceHit::object: spheres, then planes, then boxes, then meshes, in file order.
    if (object < 0)
        return "sky";
    const int spheres = static_cast<int>(scene.spheres.size());
    const int planes = static_cast<int>(scene.planes.size());
    const int boxes = static_cast<int>(scene.boxes.size());
    if (object < spheres)
        return "sphere " + std::to_string(object);
    if (object < spheres + planes)
        return "plane " + std::to_string(object - spheres);
    if (object < spheres + planes + boxes)
        return "box " + std::to_string(object - spheres - planes);
    return "mesh " + std::to_string(object - spheres - planes - boxes);
}

std::string materialLabel(const Scene &scene, int material)
{
    if (material < 0 || material >= static_cast<int>(scene.materials.size()))
        return "";
    const std::string &name = scene.materials[static_cast<std::size_t>(material)].name;
    return name.empty() ? "material " + std::to_string(material) : name;
}

} // namespace rt
