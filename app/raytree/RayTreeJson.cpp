// rayTreeJson: every number a double as the tracer has it (Qt writes the shortest text that
// reads back to the same double); an infinite distance (a ray to the sky) is null.
#include "raytree/RayLabels.h"
#include "raytree/RayTreeReport.h"

#include <QJsonArray>

#include <cmath>

namespace rt {

namespace {

using reference::RayKind;
using reference::RayRecord;

QJsonArray vector(const glm::dvec3 &v)
{
    return {v.x, v.y, v.z};
}

QJsonValue orNull(bool present, const QJsonValue &value)
{
    return present ? value : QJsonValue(QJsonValue::Null);
}

QJsonObject rayJson(const RayRecord &ray, const Scene &scene)
{
    const bool met = ray.traced() && ray.object >= 0;
    const bool queueRay = ray.traced() && ray.kind != RayKind::Shadow;
    QJsonObject json {{QStringLiteral("index"), ray.index}, {QStringLiteral("parent"), ray.parent},
        {QStringLiteral("sample"), ray.sample}, {QStringLiteral("kind"), QString::fromStdString(rayKindName(ray.kind))},
        {QStringLiteral("depth"), ray.depth}, {QStringLiteral("power"), ray.power},
        {QStringLiteral("origin"), vector(ray.origin)}, {QStringLiteral("direction"), vector(ray.direction)},
        {QStringLiteral("dropped"), orNull(!ray.traced(), QString::fromStdString(rayDropName(ray.dropped)))},
        {QStringLiteral("end"), orNull(ray.traced() && std::isfinite(ray.distance), vector(ray.end))},
        {QStringLiteral("distance"), orNull(ray.traced() && std::isfinite(ray.distance), ray.distance)},
        {QStringLiteral("hit"), orNull(ray.traced(), QString::fromStdString(objectLabel(scene, ray.object)))},
        {QStringLiteral("object"), orNull(met, ray.object)},
        {QStringLiteral("material"), orNull(met, QString::fromStdString(materialLabel(scene, ray.material)))},
        {QStringLiteral("entering"), orNull(met && ray.kind != RayKind::Shadow, ray.entering)},
        {QStringLiteral("contribution"), orNull(queueRay, vector(ray.contribution))}};
    if (ray.kind == RayKind::Shadow) {
        json.insert(QStringLiteral("light"), ray.light);
        json.insert(QStringLiteral("blocked"), ray.blocked);
        json[QStringLiteral("hit")] = orNull(ray.blocked, QString::fromStdString(objectLabel(scene, ray.object)));
    }
    if (ray.split)
        json.insert(QStringLiteral("split"),
            QJsonObject {{QStringLiteral("mirror"), !ray.powerSplit.dielectric},
                {QStringLiteral("kr"), ray.powerSplit.kr},
                {QStringLiteral("kt"), ray.powerSplit.dielectric ? 1.0 - ray.powerSplit.kr : 0.0},
                {QStringLiteral("total_internal_reflection"), ray.powerSplit.totalInternalReflection}});
    return json;
}

} // namespace

QJsonObject rayTreeJson(const reference::RayTree &tree, const Scene &scene)
{
    QJsonArray rays;
    for (const RayRecord &ray : tree.rays)
        rays.append(rayJson(ray, scene));
    return {{QStringLiteral("pixel"), QJsonArray {tree.pixelX, tree.pixelY}},
        {QStringLiteral("size"), QJsonArray {tree.width, tree.height}},
        {QStringLiteral("samples_per_pixel"), tree.samples}, {QStringLiteral("max_depth"), scene.render.maxDepth},
        {QStringLiteral("queue_size"), scene.render.queueSize}, {QStringLiteral("min_power"), scene.render.minPower},
        {QStringLiteral("rays"), rays}, {QStringLiteral("sum"), vector(tree.contributionSum())},
        {QStringLiteral("value"), vector(tree.value)}};
}

} // namespace rt
