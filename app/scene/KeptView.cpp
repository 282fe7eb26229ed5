#include "scene/KeptView.h"

#include "image/ImageFile.h"
#include "image/PngText.h"
#include "scene/SceneLoader.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace rt {

namespace {

QJsonArray vector3(const glm::dvec3 &v)
{
    return {v.x, v.y, v.z};
}

} // namespace

QByteArray keptViewJson(
    const Camera &camera, const RenderSettings &render, int width, int height, const std::string &scenePath)
{
    const QJsonObject cameraObject {{QStringLiteral("position"), vector3(camera.position)},
        {QStringLiteral("target"), vector3(camera.target)}, {QStringLiteral("up"), vector3(camera.up)},
        {QStringLiteral("fov_y"), camera.fovYDegrees}};
    const QJsonObject renderObject {{QStringLiteral("max_depth"), render.maxDepth},
        {QStringLiteral("queue_size"), render.queueSize}, {QStringLiteral("min_power"), render.minPower},
        {QStringLiteral("samples_per_pixel"), render.samplesPerPixel},
        {QStringLiteral("shading"),
            render.shading == Shading::Phong ? QStringLiteral("phong") : QStringLiteral("raytrace")}};
    const QJsonObject view {{QStringLiteral("version"), 1}, {QStringLiteral("camera"), cameraObject},
        {QStringLiteral("render"), renderObject}, {QStringLiteral("size"), QJsonArray {width, height}},
        {QStringLiteral("scene"), QString::fromStdString(scenePath)}};
    return QJsonDocument(view).toJson(QJsonDocument::Indented);
}

Camera loadKeptViewCamera(const std::string &path)
{
    const QFileInfo info(QString::fromStdString(path));
    if (!info.isFile())
        throw SceneError(path, "", info.exists() ? "is not a regular file" : "no such file");
    if (isPngFile(path)) {
        std::optional<std::string> text;
        try {
            text = readPngText(path, keptViewKeyword);
        } catch (const ImageError &e) {
            throw SceneError(path, "", e.what());
        }
        if (!text)
            throw SceneError(path, "", std::string("a PNG without a kept view (no \"") + keptViewKeyword + "\" text)");
        return parseViewCamera(QByteArray::fromStdString(*text), path);
    }
    if (info.size() > limits::maxSceneFileBytes)
        throw SceneError(path, "", "is larger than a scene file may be");
    QFile file(info.filePath());
    if (!file.open(QIODevice::ReadOnly))
        throw SceneError(path, "", "cannot open: " + file.errorString().toStdString());
    return parseViewCamera(file.readAll(), path);
}

} // namespace rt
