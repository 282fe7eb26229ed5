#include "window/KeyMaterials.h"

#include <algorithm>

namespace rt {

bool hasKeyMaterials(const Scene &scene)
{
    return std::any_of(
        scene.spheres.begin(), scene.spheres.end(), [](const Sphere &s) { return !s.keyMaterials.empty(); });
}

bool chooseKeyMaterial(Scene &scene, int choice)
{
    bool changed = false;
    for (Sphere &sphere : scene.spheres) {
        if (choice < 1 || choice > static_cast<int>(sphere.keyMaterials.size()))
            continue;
        const int material = sphere.keyMaterials[static_cast<std::size_t>(choice - 1)];
        changed = changed || material != sphere.material;
        sphere.material = material;
    }
    return changed;
}

} // namespace rt
