#include "window/KeyMaterials.h"

namespace rt {

bool hasKeyMaterials(const Scene &scene)
{
    return !scene.keyMaterials.empty();
}

bool chooseKeyMaterial(Scene &scene, int choice)
{
    bool changed = false;
    for (const KeyMaterials &keys : scene.keyMaterials) {
        if (choice < 1 || choice > static_cast<int>(keys.materials.size()))
            continue;
        const int material = keys.materials[static_cast<std::size_t>(choice - 1)];
        Sphere &sphere = scene.spheres.at(static_cast<std::size_t>(keys.sphere));
        changed = changed || material != sphere.material;
        sphere.material = material;
    }
    return changed;
}

} // namespace rt
