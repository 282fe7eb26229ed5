#include "window/RayTreePanel.h"

#include "raytree/RayLabels.h"

#include <cmath>

namespace rt {

namespace {

using reference::RayDrop;
using reference::RayKind;
using reference::RayRecord;

QString number(double value)
{
    return QString::number(value, 'g', 4);
}

QString colour(const glm::dvec3 &c)
{
    return QStringLiteral("(%1, %2, %3)").arg(number(c.r), number(c.g), number(c.b));
}

// The object and material: "sphere 0 (glass)"; names as the scene file has them.
QString thing(const Scene &scene, int object, int material)
{
    return QStringLiteral("%1 (%2)").arg(
        QString::fromStdString(objectLabel(scene, object)), QString::fromStdString(materialLabel(scene, material)));
}

} // namespace

QString RayTreePanel::kindName(RayKind kind)
{
    switch (kind) {
    case RayKind::Primary:
        return tr("primary");
    case RayKind::Reflected:
        return tr("reflected");
    case RayKind::Refracted:
        return tr("refracted");
    case RayKind::Shadow:
        return tr("shadow");
    }
    return {};
}

QString RayTreePanel::dropReason(RayDrop why)
{
    switch (why) {
    case RayDrop::TooDeep:
        return tr("dropped: deeper than max depth");
    case RayDrop::TooWeak:
        return tr("dropped: below min power");
    case RayDrop::QueueFull:
        return tr("dropped: queue full");
    case RayDrop::None:
        break;
    }
    return {};
}

QString RayTreePanel::metText(const RayRecord &ray, const Scene &scene)
{
    if (!ray.traced())
        return dropReason(ray.dropped);
    if (ray.kind == RayKind::Shadow)
        return ray.blocked ? tr("light %1 blocked by %2 at %3")
                                 .arg(ray.light)
                                 .arg(thing(scene, ray.object, ray.material), number(ray.distance))
                           : tr("reaches light %1").arg(ray.light);
    if (ray.object < 0)
        return tr("sky");
    QString met = (ray.entering ? tr("%1 entering at %2") : tr("%1 leaving at %2"))
                      .arg(thing(scene, ray.object, ray.material), number(ray.distance));
    if (!ray.split)
        return met;
    if (!ray.powerSplit.dielectric)
        return tr("%1, mirror").arg(met);
    if (ray.powerSplit.totalInternalReflection)
        return tr("%1, total internal reflection").arg(met);
    return tr("%1, Fresnel kr %2 kt %3").arg(met, number(ray.powerSplit.kr), number(1.0 - ray.powerSplit.kr));
}

QString RayTreePanel::rowText(const RayRecord &ray, const Scene &scene, bool samples)
{
    QString row = ray.parent < 0 ? QStringLiteral("#%1").arg(ray.index)
                                 : QStringLiteral("#%1<%2").arg(ray.index).arg(ray.parent);
    if (samples)
        row += tr(" s%1").arg(ray.sample);
    row += tr(" %1 d%2 p %3: %4").arg(kindName(ray.kind)).arg(ray.depth).arg(number(ray.power), metText(ray, scene));
    if (ray.traced() && ray.kind != RayKind::Shadow)
        row += tr("; adds %1").arg(colour(ray.contribution));
    return row;
}

QStringList RayTreePanel::lines(const reference::RayTree &tree, const Scene &scene)
{
    QStringList lines;
    lines << tr("rays of pixel %1,%2 (max depth %3, queue %4, min power %5; Y hides)")
                 .arg(tree.pixelX)
                 .arg(tree.pixelY)
                 .arg(scene.render.maxDepth)
                 .arg(scene.render.queueSize)
                 .arg(number(scene.render.minPower));
    const bool samples = tree.samples > 1;
    const int rows = static_cast<int>(tree.rays.size());
    for (int k = 0; k < std::min(rows, maxRows); ++k)
        lines << rowText(tree.rays[static_cast<std::size_t>(k)], scene, samples);
    if (rows > maxRows)
        lines << tr("... %1 more rays (raytrace --explain %2,%3 lists them all)")
                     .arg(rows - maxRows)
                     .arg(tree.pixelX)
                     .arg(tree.pixelY);
    lines << tr("%1 rays, %2 shadow, %3 dropped; sum of contributions = pixel value %4")
                 .arg(rows)
                 .arg(tree.shadowRayCount())
                 .arg(tree.droppedCount())
                 .arg(colour(tree.contributionSum()));
    return lines;
}

} // namespace rt
