#include "raytree/RayTreePainter.h"

#include "image/Image.h"
#include "raytree/ViewProjection.h"

#include <QImage>
#include <QPainter>
#include <QPolygonF>

#include <algorithm>
#include <cmath>

namespace rt {

namespace {

// The arrow head of a sky ray and the cross of a blocked shadow ray, in line widths.
constexpr double arrowLength = 6.0, arrowHalfWidth = 3.0, crossHalfSize = 3.0;
// A segment drawn shorter than this is seen end on, and drawn as a dot of radius lineWidth.
constexpr double endOnLength = 0.5;

QPointF toPoint(const glm::dvec2 &p)
{
    return {p.x, p.y};
}

} // namespace

QColor rayColour(reference::RayKind kind, bool blocked)
{
    using reference::RayKind;
    switch (kind) {
    case RayKind::Primary:
        return {255, 220, 0}; // yellow
    case RayKind::Reflected:
        return {0, 220, 255}; // cyan
    case RayKind::Refracted:
        return {255, 60, 200}; // magenta
    case RayKind::Shadow:
        return blocked ? QColor(255, 40, 40) : QColor(60, 255, 90); // red where blocked, green where lit
    }
    return Qt::white;
}

double rayOpacity(double power)
{
    // The square root lifts the weak rays: a 4 % Fresnel reflection is drawn at 0.4.
    return std::clamp(std::sqrt(std::max(power, 0.0)), 0.25, 1.0);
}

RayTreePainter::RayTreePainter(const std::vector<RaySegment> &segments)
    : m_segments(segments)
{
}

void RayTreePainter::paint(QPainter &painter, const Camera &camera, double width, double height) const
{
    const ViewProjection projection(camera, width, height);
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing, true);
    // Drawn weakest first, so that the rays that carry the pixel lie on top.
    std::vector<RaySegment> order = m_segments;
    std::stable_sort(order.begin(), order.end(),
        [](const RaySegment &a, const RaySegment &b) { return rayOpacity(a.power) < rayOpacity(b.power); });
    for (const RaySegment &segment : order) {
        const auto line = projection.projectSegment(segment.from, segment.to);
        if (!line)
            continue;
        QColor colour = rayColour(segment.kind, segment.blocked);
        colour.setAlphaF(rayOpacity(segment.power));
        QPen pen(colour, lineWidth, segment.kind == reference::RayKind::Shadow ? Qt::DashLine : Qt::SolidLine);
        pen.setCapStyle(Qt::RoundCap);
        painter.setPen(pen);
        const QPointF from = toPoint(line->first), to = toPoint(line->second);
        const QPointF along = to - from;
        const double length = std::hypot(along.x(), along.y());
        if (length < endOnLength) {
            // Seen end on (the primary ray from its own camera): a dot.
            painter.setPen(Qt::NoPen);
            painter.setBrush(colour);
            painter.drawEllipse(to, lineWidth, lineWidth);
            painter.setBrush(Qt::NoBrush);
        } else {
            painter.drawLine(from, to);
        }
        if (segment.toSky && length >= endOnLength) {
            // The arrow head at the far end, along the drawn line.
            const QPointF unit = along / length;
            const QPointF normal(-unit.y(), unit.x());
            const QPointF base = to - unit * (arrowLength * lineWidth);
            painter.setPen(Qt::NoPen);
            painter.setBrush(colour);
            painter.drawPolygon(QPolygonF(
                {to, base + normal * (arrowHalfWidth * lineWidth), base - normal * (arrowHalfWidth * lineWidth)}));
            painter.setBrush(Qt::NoBrush);
        }
        if (segment.blocked) {
            const double s = crossHalfSize * lineWidth;
            pen.setStyle(Qt::SolidLine);
            painter.setPen(pen);
            painter.drawLine(to + QPointF(-s, -s), to + QPointF(s, s));
            painter.drawLine(to + QPointF(-s, s), to + QPointF(s, -s));
        }
    }
    painter.restore();
}

void drawRayTreeOver(Image &image, const std::vector<RaySegment> &segments, const Camera &camera)
{
    if (image.empty())
        return;
    QImage layer(image.width, image.height, QImage::Format_ARGB32_Premultiplied);
    layer.fill(Qt::transparent);
    {
        QPainter painter(&layer);
        RayTreePainter(segments).paint(painter, camera, image.width, image.height);
    }
    // "Over" with the layer's premultiplied colour: out = layer + (1 - alpha) image, the
    // layer's 8-bit levels read as values in [0, 1] as a PNG holds them (no gamma).
    for (int y = 0; y < image.height; ++y) {
        const auto *row = reinterpret_cast<const QRgb *>(layer.constScanLine(y));
        for (int x = 0; x < image.width; ++x) {
            const QRgb p = row[x];
            const float alpha = static_cast<float>(qAlpha(p)) / 255.0f;
            if (alpha == 0.0f)
                continue;
            const glm::vec3 over(qRed(p) / 255.0f, qGreen(p) / 255.0f, qBlue(p) / 255.0f);
            image.set(x, y, over + (1.0f - alpha) * image.at(x, y));
        }
    }
}

} // namespace rt
