#include "differential/SceneGenerator.h"

#include <QJsonArray>

#include <glm/mat3x3.hpp>
#include <glm/trigonometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace rt::differential {

namespace {

// SplitMix64 (Steele et al. 2014): tiny, well mixed, and the same numbers everywhere.
class Random {
public:
    explicit Random(std::uint64_t seed)
        : m_state(seed)
    {
    }

    std::uint64_t next()
    {
        std::uint64_t z = (m_state += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; } // [0, 1)
    double range(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    double logRange(double lo, double hi) { return lo * std::pow(hi / lo, uniform()); }
    int integer(int lo, int hi) { return lo + static_cast<int>(next() % static_cast<std::uint64_t>(hi - lo + 1)); }
    bool chance(double p) { return uniform() < p; }

private:
    std::uint64_t m_state;
};

QJsonArray vec(double x, double y, double z)
{
    return {x, y, z};
}

QJsonArray randomVector(Random &r, double extent)
{
    return vec(r.range(-extent, extent), r.range(-extent, extent), r.range(-extent, extent));
}

// A colour; sometimes one component exactly 0 or above 1 (both valid).
QJsonArray randomColor(Random &r, double bright)
{
    QJsonArray c;
    for (int i = 0; i < 3; ++i)
        c.append(r.chance(0.1) ? 0.0 : r.range(0.0, bright));
    return c;
}

double component(const QJsonArray &v, int i)
{
    return v[i].toDouble();
}

// Where the scene's structure (what the shader compiles in) is decided, from its own
// seed, and where its values are, from the scene's: see GeneratorOptions.
struct Draws {
    Random structure;
    Random value;
};

enum class Transport { None, Mirror, Dielectric };

struct MaterialPlan {
    QString name;
    bool local = true; // phong_factor > 0
    Transport transport = Transport::None; // phong_factor < 1 and what carries it on
    bool textured = false;
};

QJsonObject material(Random &v, const MaterialPlan &plan, const QString &assets)
{
    QJsonObject m;
    const bool mixed = plan.local && plan.transport != Transport::None;
    m["phong_factor"]
        = mixed ? (v.chance(0.2) ? v.logRange(1e-6, 1e-2) : v.range(0.05, 0.95)) : (plan.local ? 1.0 : 0.0);
    double eta = 0.0;
    if (plan.transport == Transport::Dielectric) {
        // Below, at and above 1, and the extremes the loader accepts.
        const int kind = v.integer(0, 5);
        eta = kind == 0 ? v.range(0.3, 0.99)
            : kind == 1 ? 1.0
            : kind == 2 ? v.range(1.01, 2.5)
            : kind == 3 ? v.logRange(1e-3, 0.3)
            : kind == 4 ? v.logRange(2.5, 1e3)
                        : 1.5;
    } else if (plan.transport == Transport::None && v.chance(0.3)) {
        eta = v.range(0.5, 2.0); // an eta no ray ever uses: phong_factor 1
    }
    m["eta"] = eta;
    if (v.chance(0.8))
        m["ambient"] = randomColor(v, 0.5);
    if (v.chance(0.9))
        m["diffuse"] = randomColor(v, 1.0);
    if (v.chance(0.7))
        m["specular"] = randomColor(v, 1.0);
    if (v.chance(0.7)) {
        const int kind = v.integer(0, 3);
        m["shininess"] = kind == 0 ? 0.0 : kind == 1 ? v.range(0.5, 200.0) : kind == 2 ? v.logRange(200.0, 1e4) : 1.0;
    }
    if (plan.textured)
        m["texture"] = assets + (v.chance(0.5) ? QStringLiteral("checker.png") : QStringLiteral("gradient.png"));
    if (v.chance(0.05))
        m["extra"] = QJsonObject {{"note", "ignored by the loader"}};
    return m;
}

// The meshes the generator places (tests/data/differential/assets/meshes): closed and
// open, flat and smooth, with and without texture coordinates, triangles and quads.
struct MeshAsset {
    const char *file;
    int triangles;
};
constexpr std::array<MeshAsset, 4> meshAssets {{
    {"meshes/octahedron.obj", 8}, // closed, flat, circumradius 1
    {"meshes/icosphere_smooth.obj", 80}, // closed, vertex normals, radius 1
    {"meshes/sheet_uv.obj", 32}, // open, curved, texture coordinates, negative indices
    {"meshes/cube_quads.obj", 12}, // closed, quads, texture coordinates, [-1, 1]^3
}};

// A transform (docs/scene-format.md, "Transforms") that takes an object of size about 1
// around its own origin to `centre` at size about `size`: scale, rotate and translate,
// each key sometimes left out, a mirroring scale now and then; or the same as a matrix.
QJsonObject randomTransform(Random &v, const QJsonArray &centre, double size)
{
    const double sx = size * v.range(0.5, 1.5), sy = size * v.range(0.5, 1.5), sz = size * v.range(0.5, 1.5);
    const bool uniform = v.chance(0.4);
    const bool mirror = v.chance(0.15);
    const glm::dvec3 scale = uniform ? glm::dvec3(sx) : glm::dvec3(mirror ? -sx : sx, sy, sz);
    const glm::dvec3 degrees
        = v.chance(0.8) ? glm::dvec3(v.range(-180, 180), v.range(-180, 180), v.range(-180, 180)) : glm::dvec3(0.0);
    const glm::dvec3 move(component(centre, 0), component(centre, 1), component(centre, 2));
    if (v.chance(0.2)) {
        // world = T Rz Ry Rx S, written out as the 4x4 matrix form
        const glm::dvec3 r = glm::radians(degrees);
        const glm::dmat3 rx(1, 0, 0, 0, std::cos(r.x), std::sin(r.x), 0, -std::sin(r.x), std::cos(r.x));
        const glm::dmat3 ry(std::cos(r.y), 0, -std::sin(r.y), 0, 1, 0, std::sin(r.y), 0, std::cos(r.y));
        const glm::dmat3 rz(std::cos(r.z), std::sin(r.z), 0, -std::sin(r.z), std::cos(r.z), 0, 0, 0, 1);
        const glm::dmat3 linear = rz * ry * rx * glm::dmat3(scale.x, 0, 0, 0, scale.y, 0, 0, 0, scale.z);
        QJsonArray m;
        for (int row = 0; row < 3; ++row) {
            for (int column = 0; column < 3; ++column)
                m.append(linear[column][row]); // glm is column-major
            m.append(move[row]);
        }
        for (double x : {0.0, 0.0, 0.0, 1.0})
            m.append(x);
        return QJsonObject {{"matrix", m}};
    }
    QJsonObject t;
    if (uniform && !mirror)
        t["scale"] = sx;
    else
        t["scale"] = vec(scale.x, scale.y, scale.z);
    if (degrees != glm::dvec3(0.0) || v.chance(0.3))
        t["rotate"] = vec(degrees.x, degrees.y, degrees.z);
    t["translate"] = centre;
    return t;
}

// Rough work per pixel in object tests, to keep a scene's cost bounded: rays traced per
// primary ray times (1 + shadow rays) times objects.
double costPerPixel(int spp, int rays, int shadowRays, int objects)
{
    return static_cast<double>(spp) * rays * (1 + shadowRays) * std::max(objects, 1);
}

} // namespace

QJsonObject generateScene(std::uint64_t seed, const GeneratorOptions &options)
{
    const auto perStructure = static_cast<std::uint64_t>(std::max(options.scenesPerStructure, 1));
    Draws d {Random((seed / perStructure) * 0x2545f4914f6cdd1dull + 17), Random(seed)};
    Random &s = d.structure;
    Random &v = d.value;

    // ---- structure
    int sphereCount = s.chance(0.8) ? s.integer(1, 5) : 0;
    const int planeCount = s.chance(0.55) ? s.integer(1, 3) : 0;
    const int boxCount = s.chance(0.4) ? s.integer(1, 2) : 0;
    if (sphereCount + planeCount + boxCount == 0 && !s.chance(0.1))
        sphereCount = 1; // now and then a scene of nothing but sky
    const int lightCount = s.chance(0.03) ? 16 : (s.chance(0.85) ? s.integer(1, 3) : 0);
    const bool phongMode = s.chance(0.1);
    const int skyKind = s.integer(0, 3); // key left out, null, bundled, folder
    const bool supersampling = s.chance(0.15);
    const std::array<int, 9> queues {1, 2, 3, 4, 5, 8, 16, 33, 64};
    const int queueSize = s.chance(0.3) ? 16 : queues[static_cast<std::size_t>(s.integer(0, 8))];
    const int materialCount = s.integer(1, 4);
    std::vector<MaterialPlan> plans;
    for (int i = 0; i < materialCount; ++i) {
        MaterialPlan p;
        p.name = QStringLiteral("m%1").arg(i);
        const int kind = s.integer(0, 4); // local only, mirror, glass, local + mirror, local + glass
        p.local = kind == 0 || kind >= 3;
        p.transport = kind == 1 || kind == 3 ? Transport::Mirror
            : kind == 2 || kind == 4         ? Transport::Dielectric
                                             : Transport::None;
        p.textured = s.chance(0.3);
        plans.push_back(p);
    }
    const auto pickMaterial = [&]() { return plans[static_cast<std::size_t>(s.integer(0, materialCount - 1))].name; };
    std::vector<QString> sphereMaterials, planeMaterials, boxMaterials;
    for (int i = 0; i < sphereCount; ++i)
        sphereMaterials.push_back(pickMaterial());
    for (int i = 0; i < planeCount; ++i)
        planeMaterials.push_back(pickMaterial());
    for (int i = 0; i < boxCount; ++i)
        boxMaterials.push_back(pickMaterial());
    // Meshes and box transforms draw from streams of their own, so that the scenes of
    // every seed from before meshes existed stay as they were, but for these additions.
    Draws meshDraws {
        Random((seed / perStructure) * 0x2545f4914f6cdd1dull + 0x6d657368ull), Random(seed ^ 0x6d65736864726177ull)};
    const int meshCount = meshDraws.structure.chance(0.25) ? meshDraws.structure.integer(1, 2) : 0;
    std::vector<int> meshKinds;
    std::vector<QString> meshMaterials;
    for (int i = 0; i < meshCount; ++i) {
        meshKinds.push_back(meshDraws.structure.integer(0, static_cast<int>(meshAssets.size()) - 1));
        meshMaterials.push_back(
            plans[static_cast<std::size_t>(meshDraws.structure.integer(0, materialCount - 1))].name);
    }
    std::vector<bool> transformedBoxes;
    for (int i = 0; i < boxCount; ++i)
        transformedBoxes.push_back(meshDraws.structure.chance(0.3));
    std::vector<bool> areaLights;
    for (int i = 0; i < lightCount; ++i)
        areaLights.push_back(s.chance(0.35));

    // ---- values. The scene's size: mostly 1, sometimes tiny or huge; sometimes far from
    // the origin.
    const double scale = v.chance(0.15) ? v.logRange(1e-3, 1e3) : 1.0;
    glm::dvec3 offset(0.0);
    if (v.chance(0.1))
        offset = {v.range(-1e4, 1e4), v.range(-1e4, 1e4), v.range(-1e4, 1e4)};
    const auto place = [&](double x, double y, double z) {
        return vec(offset.x + scale * x, offset.y + scale * y, offset.z + scale * z);
    };

    QJsonObject scene;
    scene["version"] = 1;
    QJsonObject materials;
    for (const MaterialPlan &p : plans)
        materials[p.name] = material(v, p, options.assetsPrefix);
    scene["materials"] = materials;

    QJsonArray spheres;
    for (int i = 0; i < sphereCount; ++i) {
        QJsonObject o;
        const int kind = v.integer(0, 19);
        if (kind == 0) {
            // A ground sphere of radius 1e4 (the numerics tables' case), 1e4 of the scene's
            // size where that is smaller. Not larger: float resolves a surface to R 2^-24,
            // and at R = 1.86e6 in a scene of size 186 glsl.frag loses shadows over long
            // chords (docs/differential-testing.md, open findings).
            const double radius = 1e4 * std::min(scale, 1.0);
            const QJsonArray top = place(v.range(-1, 1), -v.range(0.5, 1.5), v.range(-1, 1));
            o["center"] = vec(component(top, 0), component(top, 1) - radius, component(top, 2));
            o["radius"] = radius;
        } else {
            o["center"] = place(v.range(-2.5, 2.5), v.range(-1, 2), v.range(-2.5, 2.5));
            o["radius"] = scale * (kind == 1 ? v.logRange(1e-3, 1e-2) : v.logRange(0.1, 1.5));
        }
        o["material"] = sphereMaterials[static_cast<std::size_t>(i)];
        spheres.append(o);
    }
    QJsonArray planes;
    for (int i = 0; i < planeCount; ++i) {
        QJsonObject o;
        if (v.chance(0.4)) { // a floor, normal up: width along z, height along x
            const double half = v.range(2, 8);
            o["point"] = place(-half, v.range(-1.5, -0.5), -half);
            o["width"] = vec(0, 0, 2 * half * scale);
            o["height"] = vec(2 * half * scale, 0, 0);
        } else {
            QJsonArray w, h;
            do {
                w = randomVector(v, 3 * scale);
                h = randomVector(v, 3 * scale);
            } while (std::abs(component(w, 1) * component(h, 2) - component(w, 2) * component(h, 1))
                    + std::abs(component(w, 2) * component(h, 0) - component(w, 0) * component(h, 2))
                    + std::abs(component(w, 0) * component(h, 1) - component(w, 1) * component(h, 0))
                < 0.1 * scale * scale);
            o["point"] = place(v.range(-3, 3), v.range(-2, 2), v.range(-3, 3));
            o["width"] = w;
            o["height"] = h;
        }
        o["material"] = planeMaterials[static_cast<std::size_t>(i)];
        planes.append(o);
    }
    QJsonArray boxes;
    for (int i = 0; i < boxCount; ++i) {
        QJsonObject o;
        const double x = v.range(-2.5, 2), y = v.range(-1.5, 1.5), z = v.range(-2.5, 2);
        o["min"] = place(x, y, z);
        o["max"] = place(x + v.logRange(0.05, 2), y + v.logRange(0.05, 2), z + v.logRange(0.05, 2));
        if (transformedBoxes[static_cast<std::size_t>(i)]) {
            // The same box in its own coordinates around the origin, turned and placed.
            const QJsonArray lo = o["min"].toArray(), hi = o["max"].toArray();
            QJsonArray half, centre;
            for (int k = 0; k < 3; ++k) {
                half.append(0.5 * (component(hi, k) - component(lo, k)));
                centre.append(0.5 * (component(hi, k) + component(lo, k)));
            }
            o["min"] = vec(-component(half, 0), -component(half, 1), -component(half, 2));
            o["max"] = half;
            QJsonObject t = randomTransform(meshDraws.value, centre, 1.0);
            o["transform"] = t;
        }
        o["material"] = boxMaterials[static_cast<std::size_t>(i)];
        boxes.append(o);
    }
    QJsonArray meshes;
    for (int i = 0; i < meshCount; ++i) {
        Random &mv = meshDraws.value;
        const QJsonArray centre = place(mv.range(-2, 2), mv.range(-1, 1.5), mv.range(-2, 2));
        QJsonObject o;
        o["file"]
            = options.assetsPrefix + meshAssets[static_cast<std::size_t>(meshKinds[static_cast<std::size_t>(i)])].file;
        o["material"] = meshMaterials[static_cast<std::size_t>(i)];
        if (mv.chance(0.9))
            o["transform"] = randomTransform(mv, centre, scale * mv.logRange(0.2, 1.5));
        meshes.append(o);
    }

    // ---- render settings, each key sometimes left out (the defaults)
    int spp = supersampling ? (v.chance(0.1) ? v.integer(5, 256) : v.integer(2, 4)) : 1;
    int depth = v.chance(0.15) ? v.integer(9, 64) : v.integer(0, 8);
    const bool anyTransport
        = std::any_of(plans.begin(), plans.end(), [](const MaterialPlan &p) { return p.transport != Transport::None; });
    const bool anyGlass = std::any_of(
        plans.begin(), plans.end(), [](const MaterialPlan &p) { return p.transport == Transport::Dielectric; });
    std::vector<int> lightSamples;
    for (int i = 0; i < lightCount; ++i)
        lightSamples.push_back(v.chance(0.08) ? v.integer(17, 256) : v.integer(1, 16));
    // Keep the work bounded (a tiny image, but depth 64 through glass with 256 shadow rays
    // and 256 samples per pixel would take minutes): lower the per-pixel samples, then the
    // shadow rays, then the depth, until the scene is cheap. Only values change.
    // A mesh through the hierarchy costs about a box's faces per ray in both tracers.
    const int objects = sphereCount + planeCount + 6 * boxCount + 6 * meshCount;
    const auto raysPerPixel = [&]() {
        if (phongMode || !anyTransport)
            return 1;
        const int linear = depth + 1;
        return anyGlass ? std::min(1 << std::min(depth + 1, 20), linear * queueSize) : linear;
    };
    const auto shadowRays = [&]() {
        int n = 0;
        for (int i = 0; i < lightCount; ++i)
            n += areaLights[static_cast<std::size_t>(i)] ? lightSamples[static_cast<std::size_t>(i)] : 1;
        return n;
    };
    constexpr double budget = 2e5;
    while (costPerPixel(spp, raysPerPixel(), shadowRays(), objects) > budget) {
        if (spp > 2)
            spp = std::max(2, spp / 2);
        else if (shadowRays() > lightCount) {
            for (int &n : lightSamples)
                n = std::max(1, n / 2);
        } else if (depth > 0)
            depth = depth / 2;
        else
            break;
    }

    QJsonArray lights;
    for (int i = 0; i < lightCount; ++i) {
        QJsonObject l;
        l["position"] = place(v.range(-5, 5), v.range(1, 6), v.range(-5, 5));
        if (v.chance(0.8))
            l["color"] = randomColor(v, v.chance(0.1) ? 20.0 : 1.2);
        if (areaLights[static_cast<std::size_t>(i)])
            l["radius"] = scale * (v.chance(0.1) ? v.logRange(1e-4, 1e-2) : v.range(0.05, 1.0));
        else if (v.chance(0.2))
            l["radius"] = 0.0;
        // samples is validated even for a point light; 1 is its default.
        const int n = lightSamples[static_cast<std::size_t>(i)];
        if (n != 1 || v.chance(0.5))
            l["samples"] = n;
        lights.append(l);
    }

    // ---- camera: usually looking at the middle from outside; sometimes inside an object,
    // sometimes with a tiny or a huge field of view or a tilted up.
    QJsonObject camera;
    const double distance = v.range(3, 10);
    const double azimuth = v.range(0, 6.283185307179586), elevation = v.range(-0.3, 1.2);
    QJsonArray position = place(distance * std::cos(elevation) * std::sin(azimuth), distance * std::sin(elevation),
        distance * std::cos(elevation) * std::cos(azimuth));
    QJsonArray target = place(v.range(-0.5, 0.5), v.range(-0.5, 0.5), v.range(-0.5, 0.5));
    if (v.chance(0.1) && (!spheres.isEmpty() || !boxes.isEmpty())) {
        if (!spheres.isEmpty()) {
            const QJsonObject sphere = spheres[0].toObject();
            const QJsonArray c = sphere["center"].toArray();
            const double r = sphere["radius"].toDouble() * v.range(0.0, 0.9);
            position = vec(component(c, 0) + r * 0.6, component(c, 1) + r * 0.48, component(c, 2) + r * 0.64);
        } else {
            const QJsonObject box = boxes[0].toObject();
            const QJsonArray lo = box["min"].toArray(), hi = box["max"].toArray();
            position = vec(0.5 * (component(lo, 0) + component(hi, 0)), 0.5 * (component(lo, 1) + component(hi, 1)),
                0.5 * (component(lo, 2) + component(hi, 2)));
        }
        target = vec(component(position, 0) + v.range(-1, 1) * scale, component(position, 1) + v.range(-1, 1) * scale,
            component(position, 2) + scale);
    }
    camera["position"] = position;
    camera["target"] = target;
    camera["up"] = v.chance(0.8) ? vec(0, 1, 0) : vec(v.range(-0.5, 0.5), v.range(0.5, 2), v.range(-0.5, 0.5));
    const int fovKind = v.integer(0, 19);
    camera["fov_y"] = fovKind == 0 ? v.logRange(1e-2, 5) : fovKind == 1 ? v.range(150, 179.5) : v.range(30, 80);
    scene["camera"] = camera;

    if (skyKind == 1)
        scene["skybox"] = QJsonValue::Null;
    else if (skyKind == 2) {
        const std::array<const char *, 3> bundled {"lake", "sunset", "orientation"};
        scene["skybox"] = bundled[static_cast<std::size_t>(s.integer(0, 2))];
    } else if (skyKind == 3)
        scene["skybox"] = options.assetsPrefix + QStringLiteral("sky");
    if (v.chance(0.7))
        scene["ambient"] = randomColor(v, 0.4);
    if (!lights.isEmpty() || v.chance(0.5))
        scene["lights"] = lights;
    if (!spheres.isEmpty() || v.chance(0.5))
        scene["spheres"] = spheres;
    if (!planes.isEmpty() || v.chance(0.5))
        scene["planes"] = planes;
    if (!boxes.isEmpty() || v.chance(0.5))
        scene["boxes"] = boxes;
    if (!meshes.isEmpty() || meshDraws.value.chance(0.1))
        scene["meshes"] = meshes;

    QJsonObject render;
    if (depth != 8 || v.chance(0.5))
        render["max_depth"] = depth;
    if (queueSize != 16 || v.chance(0.5))
        render["queue_size"] = queueSize;
    const int powerKind = v.integer(0, 4);
    if (powerKind == 1)
        render["min_power"] = 0.0;
    else if (powerKind == 2)
        render["min_power"] = v.logRange(1e-6, 0.5);
    else if (powerKind == 3)
        render["min_power"] = 0.001;
    if (spp != 1 || v.chance(0.5))
        render["samples_per_pixel"] = spp;
    if (phongMode)
        render["shading"] = "phong";
    else if (v.chance(0.3))
        render["shading"] = "raytrace";
    if (!render.isEmpty() || v.chance(0.5))
        scene["render"] = render;
    if (v.chance(0.05))
        scene["extra"] = QJsonObject {{"generator", "differential"}, {"seed", QString::number(seed)}};
    return scene;
}

} // namespace rt::differential
