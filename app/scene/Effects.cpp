#include "scene/Effects.h"

#include <tuple>

namespace rt {

namespace {

bool *effectByName(Effects &effects, const std::string &name)
{
    if (name == "reflection")
        return &effects.reflection;
    if (name == "refraction")
        return &effects.refraction;
    if (name == "shadows")
        return &effects.shadows;
    if (name == "local")
        return &effects.local;
    return nullptr;
}

} // namespace

bool Effects::operator==(const Effects &other) const
{
    return std::tie(reflection, refraction, shadows, local)
        == std::tie(other.reflection, other.refraction, other.shadows, other.local);
}

const std::vector<std::string> &effectNames()
{
    static const std::vector<std::string> names {"reflection", "refraction", "shadows", "local"};
    return names;
}

bool switchEffectOff(Effects &effects, const std::string &name)
{
    bool *effect = effectByName(effects, name);
    if (effect)
        *effect = false;
    return effect != nullptr;
}

std::vector<std::string> effectsOff(const Effects &effects)
{
    std::vector<std::string> off;
    Effects copy = effects;
    for (const std::string &name : effectNames()) {
        if (!*effectByName(copy, name))
            off.push_back(name);
    }
    return off;
}

} // namespace rt
