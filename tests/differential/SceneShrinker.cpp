#include "differential/SceneShrinker.h"

#include <QJsonArray>
#include <QSet>

#include <cmath>

namespace rt::differential {

namespace {

// Optional keys by where they are (docs/scene-format.md: every key with a default).
const char *const topLevelOptional[]
    = {"skybox", "ambient", "lights", "spheres", "planes", "boxes", "meshes", "render", "extra"};
const char *const materialOptional[] = {"texture", "ambient", "diffuse", "specular", "shininess", "extra"};
const char *const lightOptional[] = {"color", "radius", "samples", "extra"};
const char *const renderOptional[] = {"max_depth", "queue_size", "min_power", "samples_per_pixel", "shading", "extra"};
const char *const objectArrays[] = {"spheres", "planes", "boxes", "meshes", "lights"};

// x to `digits` significant digits (exact for what it already is).
double rounded(double x, int digits)
{
    if (x == 0.0 || !std::isfinite(x))
        return x;
    const double magnitude = std::pow(10.0, digits - 1 - std::floor(std::log10(std::abs(x))));
    return std::round(x * magnitude) / magnitude;
}

class Shrinker {
public:
    Shrinker(ShrinkCase start, const StillDisagrees &test)
        : m_best(std::move(start))
        , m_test(test)
    {
    }

    ShrinkCase run()
    {
        bool progress = true;
        while (progress) {
            progress = false;
            progress |= dropArrayElements();
            progress |= dropUnusedMaterials();
            progress |= dropOptionalKeys();
            progress |= roundNumbers();
            progress |= shrinkImage();
        }
        return m_best;
    }

private:
    bool attempt(const ShrinkCase &candidate)
    {
        if (!m_test(candidate))
            return false;
        m_best = candidate;
        return true;
    }

    bool dropArrayElements()
    {
        bool progress = false;
        for (const char *key : objectArrays) {
            for (int i = m_best.scene.value(key).toArray().size() - 1; i >= 0; --i) {
                ShrinkCase c = m_best;
                QJsonArray array = c.scene.value(key).toArray();
                array.removeAt(i);
                c.scene[key] = array;
                progress |= attempt(c);
            }
        }
        return progress;
    }

    bool dropUnusedMaterials()
    {
        QSet<QString> used;
        for (const char *key : {"spheres", "planes", "boxes", "meshes"})
            for (const QJsonValue &object : m_best.scene.value(key).toArray())
                used.insert(object.toObject().value("material").toString());
        bool progress = false;
        for (const QString &name : m_best.scene.value("materials").toObject().keys()) {
            if (used.contains(name))
                continue;
            ShrinkCase c = m_best;
            QJsonObject materials = c.scene.value("materials").toObject();
            materials.remove(name);
            c.scene["materials"] = materials;
            progress |= attempt(c);
        }
        return progress;
    }

    // Applies `edit` to a copy of the scene (false: nothing to edit) and keeps the copy
    // if the disagreement stays.
    template<typename Edit> bool attemptEdit(const Edit &edit)
    {
        ShrinkCase c = m_best;
        if (!edit(c.scene))
            return false;
        return attempt(c);
    }

    bool dropOptionalKeys()
    {
        bool progress = false;
        for (const char *key : topLevelOptional) {
            progress |= attemptEdit([key](QJsonObject &s) {
                if (!s.contains(key))
                    return false;
                s.remove(key);
                return true;
            });
        }
        for (const QString &name : m_best.scene.value("materials").toObject().keys())
            for (const char *key : materialOptional)
                progress |= attemptEdit([&name, key](QJsonObject &s) {
                    QJsonObject materials = s.value("materials").toObject();
                    QJsonObject m = materials.value(name).toObject();
                    if (!m.contains(key))
                        return false;
                    m.remove(key);
                    materials[name] = m;
                    s["materials"] = materials;
                    return true;
                });
        for (int i = 0; i < m_best.scene.value("lights").toArray().size(); ++i)
            for (const char *key : lightOptional)
                progress |= attemptEdit([i, key](QJsonObject &s) {
                    QJsonArray lights = s.value("lights").toArray();
                    QJsonObject l = lights[i].toObject();
                    if (!l.contains(key))
                        return false;
                    l.remove(key);
                    lights[i] = l;
                    s["lights"] = lights;
                    return true;
                });
        // A box or mesh without its transform (a box then axis-aligned where its own
        // coordinates put it).
        for (const char *array : {"boxes", "meshes"})
            for (int i = 0; i < m_best.scene.value(array).toArray().size(); ++i)
                progress |= attemptEdit([i, array](QJsonObject &s) {
                    QJsonArray objects = s.value(array).toArray();
                    QJsonObject o = objects[i].toObject();
                    if (!o.contains("transform"))
                        return false;
                    o.remove("transform");
                    objects[i] = o;
                    s[array] = objects;
                    return true;
                });
        for (const char *key : renderOptional)
            progress |= attemptEdit([key](QJsonObject &s) {
                QJsonObject render = s.value("render").toObject();
                if (!render.contains(key))
                    return false;
                render.remove(key);
                s["render"] = render;
                return true;
            });
        return progress;
    }

    // Every number of the scene to 2, then 3 significant digits where that keeps the
    // disagreement: a scene a person can read.
    static QJsonValue roundedValue(const QJsonValue &value, int digits)
    {
        if (value.isDouble())
            return rounded(value.toDouble(), digits);
        if (value.isArray()) {
            QJsonArray out;
            for (const QJsonValue &v : value.toArray())
                out.append(roundedValue(v, digits));
            return out;
        }
        if (value.isObject()) {
            QJsonObject out = value.toObject();
            for (auto it = out.begin(); it != out.end(); ++it)
                it.value() = roundedValue(it.value(), digits);
            return out;
        }
        return value;
    }

    bool roundNumbers()
    {
        bool progress = false;
        for (const QString &key : m_best.scene.keys()) {
            if (key == QLatin1String("extra"))
                continue;
            for (int digits : {2, 3}) {
                const QJsonValue before = m_best.scene.value(key);
                const QJsonValue after = roundedValue(before, digits);
                if (after == before)
                    break;
                ShrinkCase c = m_best;
                c.scene[key] = after;
                if (attempt(c)) {
                    progress = true;
                    break;
                }
            }
        }
        return progress;
    }

    bool shrinkImage()
    {
        bool progress = false;
        while (m_best.width > 1 && m_best.height > 1) {
            ShrinkCase c = m_best;
            c.width = (c.width + 1) / 2;
            c.height = (c.height + 1) / 2;
            if (!attempt(c))
                break;
            progress = true;
        }
        return progress;
    }

    ShrinkCase m_best;
    const StillDisagrees &m_test;
};

} // namespace

ShrinkCase shrinkScene(const ShrinkCase &start, const StillDisagrees &stillDisagrees)
{
    return Shrinker(start, stillDisagrees).run();
}

} // namespace rt::differential
