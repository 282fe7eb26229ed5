#include "differential/DifferentialRun.h"

#include "context/HeadlessContext.h"
#include "gl/RayRenderer.h"
#include "image/ImageFile.h"
#include "reference/ReferenceTracer.h"
#include "scene/SceneLoader.h"

#include <QDir>
#include <QFile>
#include <QJsonDocument>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>

#include <array>
#include <cmath>
#include <vector>

namespace rt::differential {

namespace {

constexpr std::size_t maxCachedPrograms = 64;

bool pixelOver(const Image &a, const Image &b, int x, int y, double threshold)
{
    const std::size_t i = a.index(x, y);
    for (int c = 0; c < 3; ++c) {
        if (!(std::abs(double(a.pixels[i + c]) - double(b.pixels[i + c])) <= threshold)) // NaN is over
            return true;
    }
    return false;
}

// The scenes whose reference images explain a pixel: the camera moved and turned by
// `shift` of the viewing distance, its position and its target each toward a corner of a
// tetrahedron (a different one), so that no direction rounding could take is far from one
// of them (turning matters at grazing incidence, where the shader's errors along a surface
// grow as 1/cos theta, the edge slack of line_plane_intersection among them, as a turned
// ray's hit does); and every sphere grown and shrunk by `radiusScale`, what rounding its
// centre and radius to float can do (for a ground sphere of radius 1e4, ~1e-3: far more
// than the camera's move), and by a half and a quarter of that: a pixel's value need not be
// monotonic in the radius (a thin line of the sky seen in a curved mirror over a glass ground
// of radius 1e4 showed in glsl.frag as it does with the ground grown by 5e-4, half an ulp
// of R, and neither at -2^-22 nor at +2^-22).
std::vector<Scene> perturbedScenes(const Scene &scene, const Tolerance &tolerance)
{
    const double distance = glm::length(scene.camera.target - scene.camera.position);
    const std::array<glm::dvec3, 4> corners {
        glm::dvec3(1, 1, 1), glm::dvec3(1, -1, -1), glm::dvec3(-1, 1, -1), glm::dvec3(-1, -1, 1)};
    std::vector<Scene> perturbed;
    for (std::size_t k = 0; k < corners.size(); ++k) {
        Scene &moved = perturbed.emplace_back(scene);
        moved.camera.position += tolerance.cameraShift * distance * glm::normalize(corners[k]);
        moved.camera.target += tolerance.cameraShift * distance * glm::normalize(corners[(k + 1) % corners.size()]);
    }
    if (!scene.spheres.empty()) {
        for (double sign : {-1.0, 1.0}) {
            for (double share : {0.25, 0.5, 1.0}) {
                Scene &rounded = perturbed.emplace_back(scene);
                for (Sphere &sphere : rounded.spheres)
                    sphere.radius *= 1.0 + sign * share * tolerance.radiusScale;
            }
        }
    }
    return perturbed;
}

} // namespace

QString Verdict::summary() const
{
    return QStringLiteral("%1: %2 pixels over, %3 unexplained; %4")
        .arg(agrees ? QStringLiteral("agrees") : QStringLiteral("DISAGREES"))
        .arg(pixelsOver)
        .arg(unexplained)
        .arg(QString::fromStdString(difference.summary()));
}

DifferentialRunner::DifferentialRunner(QString assetsDir, Tolerance tolerance)
    : m_assetsDir(std::move(assetsDir))
    , m_tolerance(tolerance)
    , m_context(createHeadlessContext(Backend::Egl, GlProfile::Core))
    , m_renderer(std::make_unique<RayRenderer>(m_context->resolver()))
{
}

DifferentialRunner::~DifferentialRunner()
{
    m_context->makeCurrent();
    m_renderer.reset();
    m_context->doneCurrent();
}

std::size_t DifferentialRunner::programsCompiled() const
{
    return m_retiredPrograms + m_renderer->cachedProgramCount();
}

Scene DifferentialRunner::load(const QJsonObject &json, const QString &name) const
{
    return parseScene(
        QJsonDocument(json).toJson(QJsonDocument::Compact), name.toStdString(), m_assetsDir.toStdString());
}

Verdict DifferentialRunner::compare(const QJsonObject &json, int width, int height)
{
    return compare(load(json, QStringLiteral("generated.json")), width, height);
}

Verdict DifferentialRunner::compare(const Scene &scene, int width, int height)
{
    Verdict verdict;
    m_context->makeCurrent();
    // The renderer keeps every program it compiled (llvmpipe's take some 12 MB each): a
    // fresh one every so often keeps a hunt of thousands of structures in bounded memory.
    if (m_renderer->cachedProgramCount() >= maxCachedPrograms) {
        m_retiredPrograms += m_renderer->cachedProgramCount();
        m_renderer = std::make_unique<RayRenderer>(m_context->resolver());
    }
    m_renderer->setScene(scene);
    verdict.glsl = m_renderer->renderImage(width, height);
    verdict.reference = renderReference(scene, width, height);
    verdict.difference = compareImages(verdict.glsl, verdict.reference, m_tolerance.channel);
    std::vector<std::pair<int, int>> over;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            if (pixelOver(verdict.glsl, verdict.reference, x, y, m_tolerance.channel))
                over.emplace_back(x, y);
    verdict.pixelsOver = static_cast<long long>(over.size());
    if (!over.empty() && verdict.difference.nonFinite == 0) {
        // Each disagreeing pixel's range over the reference and its perturbed renders: a
        // value inside it (to the channel tolerance) is one some perturbation between them
        // gives (a soft shadow's share moves in steps of 1/samples as a surface moves).
        std::vector<glm::vec3> lowest, highest;
        for (const auto &[x, y] : over) {
            lowest.push_back(verdict.reference.at(x, y));
            highest.push_back(verdict.reference.at(x, y));
        }
        for (const Scene &perturbed : perturbedScenes(scene, m_tolerance)) {
            const Image image = renderReference(perturbed, width, height);
            for (std::size_t k = 0; k < over.size(); ++k) {
                lowest[k] = glm::min(lowest[k], image.at(over[k].first, over[k].second));
                highest[k] = glm::max(highest[k], image.at(over[k].first, over[k].second));
            }
        }
        const auto tolerance = static_cast<float>(m_tolerance.channel);
        for (std::size_t k = 0; k < over.size(); ++k) {
            const glm::vec3 value = verdict.glsl.at(over[k].first, over[k].second);
            const bool inside = glm::all(glm::greaterThanEqual(value, lowest[k] - tolerance))
                && glm::all(glm::lessThanEqual(value, highest[k] + tolerance));
            verdict.unexplained += inside ? 0 : 1;
        }
    } else {
        verdict.unexplained = verdict.pixelsOver; // NaN or Inf is never explained
    }
    verdict.agrees = verdict.unexplained == 0 && verdict.difference.nonFinite == 0;
    m_context->doneCurrent();
    return verdict;
}

QJsonObject withSize(QJsonObject scene, int width, int height)
{
    QJsonObject extra = scene.value("extra").toObject();
    extra["differential"] = QJsonObject {{"width", width}, {"height", height}};
    scene["extra"] = extra;
    return scene;
}

bool sizeOf(const QJsonObject &scene, int &width, int &height)
{
    const QJsonObject size = scene.value("extra").toObject().value("differential").toObject();
    width = size.value("width").toInt();
    height = size.value("height").toInt();
    return width > 0 && height > 0;
}

void writeFinding(const QString &dir, const QJsonObject &scene, int width, int height, const Verdict &verdict)
{
    QDir().mkpath(dir);
    QFile file(dir + QStringLiteral("/scene.json"));
    if (file.open(QIODevice::WriteOnly))
        file.write(QJsonDocument(withSize(scene, width, height)).toJson(QJsonDocument::Indented));
    writeImage((dir + QStringLiteral("/glsl.exr")).toStdString(), verdict.glsl);
    writeImage((dir + QStringLiteral("/reference.exr")).toStdString(), verdict.reference);
    writeImage((dir + QStringLiteral("/difference.png")).toStdString(),
        differenceImage(verdict.glsl, verdict.reference, 10.0f));
}

} // namespace rt::differential
