#include "bench/ScalingScene.h"

#include "scene/SceneLoader.h"

#include <QDir>
#include <QJsonDocument>
#include <QRegularExpression>
#include <QStringList>

#include <glm/vec2.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

namespace rt {

namespace {

// Uniform in [0, 1) from the top 27 bits of mt19937's output: the same on every
// platform, which std::uniform_real_distribution is not required to be.
class Random {
public:
    explicit Random(std::uint32_t seed)
        : m_engine(seed)
    {
    }
    double uniform() { return static_cast<double>(m_engine() >> 5U) / 134217728.0; }
    double uniform(double low, double high) { return low + (high - low) * uniform(); }
    // 0 .. count - 1.
    std::size_t index(std::size_t count)
    {
        return std::min(count - 1, static_cast<std::size_t>(uniform() * static_cast<double>(count)));
    }
    // Fisher-Yates with the draws above.
    template<typename T> void shuffle(std::vector<T> &values)
    {
        for (std::size_t i = values.size(); i > 1; --i)
            std::swap(values[i - 1], values[index(i)]);
    }

private:
    std::mt19937 m_engine;
};

// Four decimals are far below a pixel and keep the file readable.
double rounded(double value)
{
    return std::round(value * 1e4) / 1e4;
}

QJsonArray vector3(double x, double y, double z)
{
    return {rounded(x), rounded(y), rounded(z)};
}

QJsonObject sphere(double x, double z, double floorY, double radius, const QString &material)
{
    return {{QStringLiteral("center"), vector3(x, floorY + radius, z)}, {QStringLiteral("radius"), rounded(radius)},
        {QStringLiteral("material"), material}};
}

// The square of the floor the balls stand on: its first plane, horizontal, shrunk by
// 5 % on each side so that no ball hangs over the edge.
struct FloorSquare {
    double minX = 0, minZ = 0, side = 0, y = 0;
};

glm::dvec3 readVector(const QJsonValue &value)
{
    const QJsonArray array = value.toArray();
    return {array.at(0).toDouble(), array.at(1).toDouble(), array.at(2).toDouble()};
}

FloorSquare floorSquare(const QJsonObject &showcase)
{
    const QJsonArray planes = showcase.value(QStringLiteral("planes")).toArray();
    if (planes.isEmpty())
        throw std::invalid_argument("the showcase scene has no floor plane");
    const QJsonObject floor = planes.at(0).toObject();
    const glm::dvec3 point = readVector(floor.value(QStringLiteral("point")));
    const glm::dvec3 corner
        = point + readVector(floor.value(QStringLiteral("width"))) + readVector(floor.value(QStringLiteral("height")));
    const double minX = std::min(point.x, corner.x), maxX = std::max(point.x, corner.x);
    const double minZ = std::min(point.z, corner.z), maxZ = std::max(point.z, corner.z);
    const double side = std::min(maxX - minX, maxZ - minZ);
    if (!(side > 0.0))
        throw std::invalid_argument("the showcase scene's floor is not horizontal");
    return {minX + 0.05 * side, minZ + 0.05 * side, 0.9 * side, point.y};
}

// The showcase's materials by role: Phong (phong_factor 1, no texture), mirror
// (phong_factor 0, eta 0) and glass (phong_factor 0, eta > 0), in name order.
struct MaterialRoles {
    std::vector<QString> phong;
    QString mirror, glass;
};

MaterialRoles materialRoles(const QJsonObject &materials)
{
    MaterialRoles roles;
    for (auto it = materials.begin(); it != materials.end(); ++it) {
        const QJsonObject material = it.value().toObject();
        const double phong = material.value(QStringLiteral("phong_factor")).toDouble(-1.0);
        const double eta = material.value(QStringLiteral("eta")).toDouble(-1.0);
        if (phong == 1.0 && !material.contains(QStringLiteral("texture")))
            roles.phong.push_back(it.key());
        else if (phong == 0.0 && eta == 0.0 && roles.mirror.isEmpty())
            roles.mirror = it.key();
        else if (phong == 0.0 && eta > 0.0 && roles.glass.isEmpty())
            roles.glass = it.key();
    }
    if (roles.phong.empty() || roles.mirror.isEmpty() || roles.glass.isEmpty())
        throw std::invalid_argument("the showcase scene needs a Phong, a mirror and a glass material");
    return roles;
}

// count material names: round(0.7 count) drawn from phong, round(0.15 count) mirror,
// the rest glass, in random order.
std::vector<QString> mixedMaterials(
    int count, const std::vector<QString> &phong, const QString &mirror, const QString &glass, Random &random)
{
    const int phongCount = static_cast<int>(std::lround(0.70 * count));
    const int mirrorCount = std::min(count - phongCount, static_cast<int>(std::lround(0.15 * count)));
    std::vector<QString> names;
    for (int i = 0; i < count; ++i) {
        if (i < phongCount)
            names.push_back(phong[random.index(phong.size())]);
        else
            names.push_back(i < phongCount + mirrorCount ? mirror : glass);
    }
    random.shuffle(names);
    return names;
}

// A colour of hue h in [0, 1) at saturation s and value v (HSV).
glm::dvec3 hsv(double h, double s, double v)
{
    const double sector = h * 6.0;
    const int i = static_cast<int>(std::floor(sector)) % 6;
    const double f = sector - std::floor(sector);
    const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
    switch (i) {
    case 0:
        return {v, t, p};
    case 1:
        return {q, v, p};
    case 2:
        return {p, v, t};
    case 3:
        return {p, q, v};
    case 4:
        return {t, p, v};
    default:
        return {v, p, q};
    }
}

QJsonArray colour(const glm::dvec3 &c)
{
    return vector3(c.x, c.y, c.z);
}

} // namespace

QJsonObject showcaseFloorDocument(const QJsonObject &showcase)
{
    QJsonObject document = showcase;
    for (const char *objects : {"spheres", "boxes", "meshes"})
        document.remove(QString::fromLatin1(objects));
    QJsonArray planes;
    planes.append(showcase.value(QStringLiteral("planes")).toArray().at(0));
    document.insert(QStringLiteral("planes"), planes);
    return document;
}

QByteArray GeneratedScene::json() const
{
    // Indented, with each vector on one line ("[0, 3.4, 8.2]") instead of one number a line.
    const QString indented = QString::fromUtf8(QJsonDocument(document).toJson(QJsonDocument::Indented));
    static const QRegularExpression numberArray(QStringLiteral("\\[\\s*([-0-9.e+]+(?:,\\s*[-0-9.e+]+)*)\\s*\\]"));
    QString collapsed;
    int done = 0;
    for (QRegularExpressionMatchIterator it = numberArray.globalMatch(indented); it.hasNext();) {
        const QRegularExpressionMatch match = it.next();
        collapsed += indented.mid(done, match.capturedStart() - done);
        collapsed += QLatin1Char('[')
            + match.captured(1)
                  .split(QLatin1Char(','))
                  .replaceInStrings(QRegularExpression(QStringLiteral("\\s")), QString())
                  .join(QStringLiteral(", "))
            + QLatin1Char(']');
        done = match.capturedEnd();
    }
    collapsed += indented.mid(done);
    QByteArray text = collapsed.toUtf8();
    // Splice the balls in before the document's closing brace, one per line.
    const int close = text.lastIndexOf('}');
    QByteArray balls = ",\n    \"spheres\": [\n";
    for (int i = 0; i < spheres.size(); ++i) {
        balls += "        " + QJsonDocument(spheres.at(i).toObject()).toJson(QJsonDocument::Compact);
        balls += i + 1 < spheres.size() ? ",\n" : "\n";
    }
    balls += "    ]\n";
    // The indented document ends its last member with a newline before the brace.
    const int lastMember = text.lastIndexOf('\n', close);
    return text.left(lastMember) + balls + text.mid(close);
}

GeneratedScene scalingScene(const QJsonObject &showcase, int sphereCount, std::uint32_t seed)
{
    if (sphereCount < 1)
        throw std::invalid_argument("a scaling scene needs at least one sphere");
    const FloorSquare floor = floorSquare(showcase);
    const MaterialRoles roles = materialRoles(showcase.value(QStringLiteral("materials")).toObject());
    Random random(seed);

    GeneratedScene generated;
    generated.document = showcaseFloorDocument(showcase);
    generated.document.insert(QStringLiteral("extra"),
        QJsonObject {{QStringLiteral("title"), QStringLiteral("Scaling sweep, %1 spheres").arg(sphereCount)},
            {QStringLiteral("description"),
                QStringLiteral("Generated by raytrace --bench --scaling (seed %1): %2 spheres on a jittered grid "
                               "(70 % Phong, 15 % mirror, 15 % glass) on the showcase's floor.")
                    .arg(seed)
                    .arg(sphereCount)}});

    // The cells of a k x k grid, all of them in row order where N is a square.
    const int k = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(sphereCount)) - 1e-9));
    std::vector<int> cells(static_cast<std::size_t>(k) * k);
    for (std::size_t i = 0; i < cells.size(); ++i)
        cells[i] = static_cast<int>(i);
    if (static_cast<int>(cells.size()) > sphereCount) {
        random.shuffle(cells);
        cells.resize(static_cast<std::size_t>(sphereCount));
        std::sort(cells.begin(), cells.end());
    }
    const std::vector<QString> materials = mixedMaterials(sphereCount, roles.phong, roles.mirror, roles.glass, random);

    const double cell = floor.side / k;
    const double radius = std::min(0.3 * cell, 0.5);
    // The centre moves within its cell as far as the ball still stays inside it.
    const double jitter = 0.5 * cell - radius;
    for (int i = 0; i < sphereCount; ++i) {
        const int row = cells[static_cast<std::size_t>(i)] / k, column = cells[static_cast<std::size_t>(i)] % k;
        const double x = floor.minX + (column + 0.5) * cell + random.uniform(-jitter, jitter);
        const double z = floor.minZ + (row + 0.5) * cell + random.uniform(-jitter, jitter);
        generated.spheres.append(sphere(x, z, floor.y, radius, materials[static_cast<std::size_t>(i)]));
    }
    return generated;
}

GeneratedScene ballField(const QJsonObject &showcase, int smallBalls, std::uint32_t seed)
{
    if (smallBalls < 1)
        throw std::invalid_argument("a ball field needs at least one small ball");
    const FloorSquare floor = floorSquare(showcase);
    const MaterialRoles roles = materialRoles(showcase.value(QStringLiteral("materials")).toObject());
    Random random(seed);

    GeneratedScene generated;
    generated.document = showcaseFloorDocument(showcase);
    generated.document.insert(QStringLiteral("extra"),
        QJsonObject {{QStringLiteral("title"), QStringLiteral("Ball field, %1 balls").arg(smallBalls + 3)},
            {QStringLiteral("description"),
                QStringLiteral(
                    "Generated by raytrace --ball-field %1 (seed %2): %1 small balls of twelve Phong hues, mirror "
                    "and glass (70/15/15 %) on a jittered grid around three large ones (glass, mirror, brass) on the "
                    "showcase's checker floor under the lake sky. The glass ball shows the field behind it upside "
                    "down; the mirror ball shows the whole field and the sky.")
                    .arg(smallBalls)
                    .arg(seed)}});
    // Higher than the showcase's camera, so that the field is seen from above its front edge.
    generated.document.insert(QStringLiteral("camera"),
        QJsonObject {{QStringLiteral("position"), vector3(0.0, 3.4, 8.2)},
            {QStringLiteral("target"), vector3(0.0, 0.2, -0.4)}, {QStringLiteral("up"), vector3(0.0, 1.0, 0.0)},
            {QStringLiteral("fov_y"), 45}});

    // Twelve hues at even steps around the colour wheel, plastic-like.
    QJsonObject materials = generated.document.value(QStringLiteral("materials")).toObject();
    std::vector<QString> hues;
    for (int i = 0; i < 12; ++i) {
        const glm::dvec3 diffuse = hsv(i / 12.0, 0.75, 0.85);
        const QString name = QStringLiteral("hue%1").arg(i, 2, 10, QLatin1Char('0'));
        materials.insert(name,
            QJsonObject {{QStringLiteral("phong_factor"), 1.0}, {QStringLiteral("eta"), 0.0},
                {QStringLiteral("ambient"), colour(0.3 * diffuse)}, {QStringLiteral("diffuse"), colour(diffuse)},
                {QStringLiteral("specular"), colour(glm::dvec3(0.5))}, {QStringLiteral("shininess"), 48}});
        hues.push_back(name);
    }
    generated.document.insert(QStringLiteral("materials"), materials);

    // The three large balls: a glass one in the middle, a mirror and a brass one behind it.
    struct Large {
        double x, z, radius;
        QString material;
    };
    const QString brass
        = std::find(roles.phong.begin(), roles.phong.end(), QStringLiteral("brass")) != roles.phong.end()
        ? QStringLiteral("brass")
        : roles.phong.front();
    const Large large[] = {{0.2, 0.6, 1.0, roles.glass}, {-2.3, -1.3, 0.95, roles.mirror}, {2.2, -1.6, 0.8, brass}};
    for (const Large &ball : large)
        generated.spheres.append(sphere(ball.x, ball.z, floor.y, ball.radius, ball.material));

    // The smallest grid whose cells clear of the large balls hold every small ball.
    int k = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(smallBalls))));
    std::vector<glm::dvec2> freeCells;
    for (;; ++k) {
        freeCells.clear();
        const double cell = floor.side / k;
        for (int row = 0; row < k; ++row) {
            for (int column = 0; column < k; ++column) {
                const glm::dvec2 centre(floor.minX + (column + 0.5) * cell, floor.minZ + (row + 0.5) * cell);
                const bool clear = std::all_of(std::begin(large), std::end(large), [&](const Large &ball) {
                    return std::hypot(centre.x - ball.x, centre.y - ball.z) > ball.radius + cell;
                });
                if (clear)
                    freeCells.push_back(centre);
            }
        }
        if (static_cast<int>(freeCells.size()) >= smallBalls)
            break;
    }
    random.shuffle(freeCells);
    freeCells.resize(static_cast<std::size_t>(smallBalls));
    std::sort(freeCells.begin(), freeCells.end(),
        [](const glm::dvec2 &a, const glm::dvec2 &b) { return a.y != b.y ? a.y < b.y : a.x < b.x; });
    const std::vector<QString> names = mixedMaterials(smallBalls, hues, roles.mirror, roles.glass, random);
    const double cell = floor.side / k;
    for (int i = 0; i < smallBalls; ++i) {
        const double radius = cell * random.uniform(0.22, 0.36);
        const double jitter = 0.5 * cell - radius;
        const glm::dvec2 &centre = freeCells[static_cast<std::size_t>(i)];
        generated.spheres.append(sphere(centre.x + random.uniform(-jitter, jitter),
            centre.y + random.uniform(-jitter, jitter), floor.y, radius, names[static_cast<std::size_t>(i)]));
    }
    return generated;
}

void rebaseTexturePaths(GeneratedScene &generated, const std::string &fromDir, const std::string &toDir)
{
    const QDir from(QString::fromStdString(fromDir)), to(QString::fromStdString(toDir));
    QJsonObject materials = generated.document.value(QStringLiteral("materials")).toObject();
    for (auto it = materials.begin(); it != materials.end(); ++it) {
        QJsonObject material = it.value().toObject();
        const QString texture = material.value(QStringLiteral("texture")).toString();
        if (texture.isEmpty() || QDir::isAbsolutePath(texture))
            continue;
        material.insert(QStringLiteral("texture"), to.relativeFilePath(from.absoluteFilePath(texture)));
        it.value() = material;
    }
    generated.document.insert(QStringLiteral("materials"), materials);
}

Scene sceneBeyondLimits(const GeneratedScene &generated, const std::string &fileName, const std::string &baseDir)
{
    Scene scene = parseScene(QJsonDocument(generated.document).toJson(QJsonDocument::Compact), fileName, baseDir);
    for (int i = 0; i < generated.spheres.size(); ++i) {
        const QJsonObject ball = generated.spheres.at(i).toObject();
        const QString material = ball.value(QStringLiteral("material")).toString();
        const auto named = std::find_if(scene.materials.begin(), scene.materials.end(),
            [&](const Material &m) { return m.name == material.toStdString(); });
        if (named == scene.materials.end())
            throw SceneError(fileName, "spheres[" + std::to_string(i) + "].material",
                "unknown material \"" + material.toStdString() + "\"");
        Sphere sphere;
        sphere.center = readVector(ball.value(QStringLiteral("center")));
        sphere.radius = ball.value(QStringLiteral("radius")).toDouble();
        sphere.material = static_cast<int>(named - scene.materials.begin());
        scene.spheres.push_back(sphere);
    }
    return scene;
}

} // namespace rt
