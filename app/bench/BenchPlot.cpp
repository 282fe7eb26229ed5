#include "bench/BenchPlot.h"

#include <QFont>
#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rt {

namespace {

// Room around the plot area for the title, the tick labels and the legend.
constexpr int marginLeft = 90, marginTop = 70, marginRight = 250, marginBottom = 60;
// An exact match (RMSE 0) has no place on a log axis: it is drawn at the bottom edge.
constexpr double smallestPlottedRmse = 1e-6;

// One colour per knob, told apart in print and by most colour-blind readers (Okabe-Ito).
QColor knobColour(Knob knob)
{
    switch (knob) {
    case Knob::MaxDepth:
        return QColor(0, 114, 178);
    case Knob::QueueSize:
        return QColor(86, 180, 233);
    case Knob::MinPower:
        return QColor(0, 158, 115);
    case Knob::SamplesPerPixel:
        return QColor(213, 94, 0);
    case Knob::LightSamples:
        return QColor(204, 121, 167);
    case Knob::Resolution:
        return QColor(230, 159, 0);
    case Knob::Precision:
        return QColor(90, 90, 90);
    case Knob::Shader:
        return QColor(160, 40, 40);
    }
    return Qt::black;
}

QFont font(int pixelSize, bool bold = false)
{
    QFont f(QStringLiteral("DejaVu Sans"));
    f.setPixelSize(pixelSize);
    f.setBold(bold);
    return f;
}

// A log10 axis over [low, high], widened a little so that no point sits on the frame.
struct LogAxis {
    double low = 1.0, high = 10.0;

    static LogAxis around(double smallest, double largest)
    {
        const double lo = std::log10(smallest), hi = std::log10(largest);
        const double pad = std::max(0.08 * (hi - lo), 0.05);
        return {std::pow(10.0, lo - pad), std::pow(10.0, hi + pad)};
    }
    // 0 at low, 1 at high.
    double fraction(double value) const
    {
        return (std::log10(value) - std::log10(low)) / (std::log10(high) - std::log10(low));
    }
    double decades() const { return std::log10(high) - std::log10(low); }
    // 1, 2 and 5 times the powers of ten in range; only the powers when the span is wide.
    std::vector<double> ticks() const
    {
        std::vector<double> values;
        const bool fine = decades() < 2.5;
        for (int k = static_cast<int>(std::floor(std::log10(low))); k <= static_cast<int>(std::ceil(std::log10(high)));
             ++k) {
            for (const double m : {1.0, 2.0, 5.0}) {
                const double v = m * std::pow(10.0, k);
                if ((m == 1.0 || fine) && v >= low && v <= high)
                    values.push_back(v);
            }
        }
        return values;
    }
};

// Plain decimals ("2000", "0.005"), never exponents: the axes span a few decades at most.
QString tickLabel(double value)
{
    return QString::number(
        value, 'f', value >= 1.0 ? 0 : std::max(0, static_cast<int>(-std::floor(std::log10(value)))));
}

double plottedRmse(const PointResult &point)
{
    return std::max(point.error.rmse, smallestPlottedRmse);
}

// Writes text beside the point at p, on the first side where it covers no label drawn
// before; where every side is taken (points on a plateau) the value is left out.
void drawLabel(QPainter &painter, QPointF p, const QString &text, const QColor &colour, std::vector<QRectF> &labels)
{
    const QRectF box = QFontMetricsF(painter.font()).boundingRect(text).adjusted(-1, -1, 1, 1);
    const QPointF offsets[]
        = {{8, -8}, {8, 8 + box.height()}, {-8 - box.width(), -8}, {-8 - box.width(), 8 + box.height()}};
    for (const QPointF &offset : offsets) {
        const QRectF placed = box.translated(p + offset);
        if (std::none_of(labels.begin(), labels.end(), [&](const QRectF &other) { return other.intersects(placed); })) {
            painter.setPen(colour);
            painter.drawText(p + offset, text);
            labels.push_back(placed);
            return;
        }
    }
}

void drawPanel(QPainter &painter, const QRect &area, const SceneResult &result, const std::string &machine)
{
    painter.fillRect(area, Qt::white);
    const QRect plot = area.adjusted(marginLeft, marginTop, -marginRight, -marginBottom);

    painter.setPen(Qt::black);
    painter.setFont(font(17, true));
    painter.drawText(QRect(area.left(), area.top() + 8, area.width(), 24), Qt::AlignHCenter,
        QStringLiteral("%1 at %2x%3: error against time per frame")
            .arg(QString::fromStdString(result.name))
            .arg(result.width)
            .arg(result.height));
    painter.setFont(font(12));
    painter.drawText(
        QRect(area.left(), area.top() + 34, area.width(), 20), Qt::AlignHCenter, QString::fromStdString(machine));

    if (result.points.empty())
        return;
    double msLow = std::numeric_limits<double>::max(), msHigh = 0.0;
    double rmseLow = std::numeric_limits<double>::max(), rmseHigh = 0.0;
    for (const PointResult &point : result.points) {
        msLow = std::min(msLow, point.msMedian);
        msHigh = std::max(msHigh, point.msMedian);
        rmseLow = std::min(rmseLow, plottedRmse(point));
        rmseHigh = std::max(rmseHigh, plottedRmse(point));
    }
    const LogAxis x = LogAxis::around(msLow, msHigh), y = LogAxis::around(rmseLow, rmseHigh);
    auto at = [&](double ms, double rmse) {
        return QPointF(plot.left() + x.fraction(ms) * plot.width(), plot.bottom() - y.fraction(rmse) * plot.height());
    };

    // Grid, ticks and tick labels.
    painter.setFont(font(12));
    for (const double ms : x.ticks()) {
        const double px = at(ms, y.low).x();
        painter.setPen(QColor(225, 225, 225));
        painter.drawLine(QPointF(px, plot.top()), QPointF(px, plot.bottom()));
        painter.setPen(Qt::black);
        painter.drawLine(QPointF(px, plot.bottom()), QPointF(px, plot.bottom() + 5));
        painter.drawText(QRectF(px - 40, plot.bottom() + 7, 80, 18), Qt::AlignHCenter, tickLabel(ms));
    }
    for (const double rmse : y.ticks()) {
        const double py = at(x.low, rmse).y();
        painter.setPen(QColor(225, 225, 225));
        painter.drawLine(QPointF(plot.left(), py), QPointF(plot.right(), py));
        painter.setPen(Qt::black);
        painter.drawLine(QPointF(plot.left() - 5, py), QPointF(plot.left(), py));
        painter.drawText(
            QRectF(area.left(), py - 9, marginLeft - 8, 18), Qt::AlignRight | Qt::AlignVCenter, tickLabel(rmse));
    }
    // PSNR = -20 log10(RMSE) for a peak of 1, so the log RMSE axis is a linear PSNR axis.
    const double psnrHigh = -20.0 * std::log10(y.low), psnrLow = -20.0 * std::log10(y.high);
    const double psnrStep = (psnrHigh - psnrLow) > 40.0 ? 10.0 : 5.0;
    for (double psnr = std::ceil(psnrLow / psnrStep) * psnrStep; psnr <= psnrHigh; psnr += psnrStep) {
        const double py = at(x.low, std::pow(10.0, -psnr / 20.0)).y();
        painter.drawLine(QPointF(plot.right(), py), QPointF(plot.right() + 5, py));
        painter.drawText(
            QRectF(plot.right() + 8, py - 9, 40, 18), Qt::AlignLeft | Qt::AlignVCenter, QString::number(psnr, 'f', 0));
    }
    painter.setPen(QPen(Qt::black, 1.5));
    painter.drawRect(plot);

    painter.setFont(font(13));
    painter.drawText(QRect(plot.left(), plot.bottom() + 30, plot.width(), 20), Qt::AlignHCenter,
        QStringLiteral("ms per frame (log scale)"));
    painter.save();
    painter.translate(area.left() + 18, plot.center().y());
    painter.rotate(-90);
    painter.drawText(QRect(-plot.height() / 2, -10, plot.height(), 20), Qt::AlignHCenter,
        QStringLiteral("RMSE against the converged reference (log scale)"));
    painter.restore();
    painter.save();
    painter.translate(plot.right() + 52, plot.center().y());
    painter.rotate(90);
    painter.drawText(QRect(-plot.height() / 2, -10, plot.height(), 20), Qt::AlignHCenter, QStringLiteral("PSNR (dB)"));
    painter.restore();

    // The Pareto front as the staircase of the best error reachable within a time.
    std::vector<const PointResult *> front;
    for (const PointResult &point : result.points) {
        if (point.pareto)
            front.push_back(&point);
    }
    std::sort(front.begin(), front.end(),
        [](const PointResult *a, const PointResult *b) { return a->msMedian < b->msMedian; });
    painter.save();
    painter.setClipRect(plot);
    painter.setRenderHint(QPainter::Antialiasing);
    const QPen frontPen(Qt::black, 1.5, Qt::DashLine);
    if (!front.empty()) {
        QPainterPath staircase(at(front.front()->msMedian, plottedRmse(*front.front())));
        for (std::size_t i = 1; i < front.size(); ++i) {
            staircase.lineTo(at(front[i]->msMedian, plottedRmse(*front[i - 1])));
            staircase.lineTo(at(front[i]->msMedian, plottedRmse(*front[i])));
        }
        painter.setPen(frontPen);
        painter.setBrush(Qt::NoBrush);
        painter.drawPath(staircase);
    }

    // One polyline per knob, in the order of its sweep, each point labelled with its value.
    std::vector<Knob> knobs;
    for (const PointResult &point : result.points) {
        if (std::find(knobs.begin(), knobs.end(), point.point.knob) == knobs.end())
            knobs.push_back(point.point.knob);
    }
    painter.setFont(font(11));
    std::vector<QRectF> labels;
    for (const Knob knob : knobs) {
        const QColor colour = knobColour(knob);
        QPolygonF line;
        for (const PointResult &point : result.points) {
            if (point.point.knob == knob)
                line << at(point.msMedian, plottedRmse(point));
        }
        painter.setPen(QPen(colour, 2));
        painter.setBrush(Qt::NoBrush);
        painter.drawPolyline(line);
        for (const PointResult &point : result.points) {
            if (point.point.knob != knob)
                continue;
            const QPointF p = at(point.msMedian, plottedRmse(point));
            painter.setPen(QPen(colour.darker(130), 1));
            painter.setBrush(colour);
            painter.drawEllipse(p, 4.5, 4.5);
            if (point.point.isSceneSetting) {
                painter.setPen(QPen(Qt::black, 1.2));
                painter.setBrush(Qt::NoBrush);
                painter.drawRect(QRectF(p.x() - 7, p.y() - 7, 14, 14));
            }
            if (point.pareto) {
                painter.setPen(QPen(Qt::black, 1.5));
                painter.setBrush(Qt::NoBrush);
                painter.drawEllipse(p, 8.0, 8.0);
            }
            drawLabel(painter, p, QString::fromStdString(point.point.value), colour.darker(150), labels);
        }
    }
    painter.restore();

    // Legend, in the right margin past the PSNR axis.
    const int legendLeft = plot.right() + 75;
    int row = plot.top() + 8;
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setFont(font(12));
    for (const Knob knob : knobs) {
        painter.setPen(QPen(knobColour(knob), 2));
        painter.drawLine(legendLeft, row, legendLeft + 26, row);
        painter.setBrush(knobColour(knob));
        painter.drawEllipse(QPointF(legendLeft + 13, row), 4.0, 4.0);
        painter.setPen(Qt::black);
        painter.drawText(legendLeft + 34, row + 5, QString::fromStdString(knobName(knob)));
        row += 22;
    }
    row += 8;
    painter.setBrush(Qt::NoBrush);
    painter.setPen(frontPen);
    painter.drawLine(legendLeft, row, legendLeft + 26, row);
    painter.setPen(QPen(Qt::black, 1.5));
    painter.drawEllipse(QPointF(legendLeft + 13, row), 8.0, 8.0);
    painter.drawText(legendLeft + 34, row + 5, QStringLiteral("Pareto front"));
    row += 24;
    painter.setPen(QPen(Qt::black, 1.2));
    painter.drawRect(QRectF(legendLeft + 6, row - 7, 14, 14));
    painter.drawText(legendLeft + 34, row + 5, QStringLiteral("the scene's setting"));
    row += 24;
    if (rmseLow <= smallestPlottedRmse) {
        painter.setFont(font(11));
        painter.drawText(QRect(legendLeft, row, marginRight - 80, 60), Qt::TextWordWrap,
            QStringLiteral("RMSE 0 (an exact match) is drawn at %1").arg(tickLabel(smallestPlottedRmse)));
    }
}

// One line of the scaling plot: its points (N, ms) and how it is drawn.
struct Series {
    QString name;
    QColor colour;
    Qt::PenStyle style;
    std::vector<QPointF> points;
};

std::vector<Series> scalingSeries(const ScalingResult &result)
{
    std::vector<Series> series {
        {QStringLiteral("raytrace, warm frame"), QColor(0, 114, 178), Qt::SolidLine, {}},
        {QStringLiteral("raytrace, first frame (compile + upload)"), QColor(86, 180, 233), Qt::DashLine, {}},
        {QStringLiteral("POV-Ray 3.7, trace time"), QColor(213, 94, 0), Qt::SolidLine, {}},
    };
    for (const ScalingRow &row : result.rows) {
        if (!row.refusal) {
            series[0].points.emplace_back(row.spheres, row.msMedian);
            series[1].points.emplace_back(row.spheres, row.msFirstFrame);
        }
        if (row.povRayMs)
            series[2].points.emplace_back(row.spheres, *row.povRayMs);
    }
    return series;
}

void drawScalingPanel(QPainter &painter, const QRect &area, const ScalingResult &result, const std::string &machine)
{
    painter.fillRect(area, Qt::white);
    const QRect plot = area.adjusted(marginLeft, marginTop, -marginRight, -marginBottom);
    painter.setPen(Qt::black);
    painter.setFont(font(17, true));
    painter.drawText(QRect(area.left(), area.top() + 8, area.width(), 24), Qt::AlignHCenter,
        QStringLiteral("Time per frame against the number of spheres, %1x%2, depth 8")
            .arg(result.options.timing.width)
            .arg(result.options.timing.height));
    painter.setFont(font(12));
    painter.drawText(
        QRect(area.left(), area.top() + 34, area.width(), 20), Qt::AlignHCenter, QString::fromStdString(machine));
    if (result.rows.empty())
        return;

    const std::vector<Series> series = scalingSeries(result);
    double nLow = std::numeric_limits<double>::max(), nHigh = 0.0;
    for (const ScalingRow &row : result.rows) {
        nLow = std::min(nLow, static_cast<double>(row.spheres));
        nHigh = std::max(nHigh, static_cast<double>(row.spheres));
    }
    double msLow = std::numeric_limits<double>::max(), msHigh = 0.0;
    for (const Series &line : series) {
        for (const QPointF &p : line.points) {
            msLow = std::min(msLow, p.y());
            msHigh = std::max(msHigh, p.y());
        }
    }
    if (msHigh <= 0.0)
        msLow = 1.0, msHigh = 1000.0;
    const LogAxis x = LogAxis::around(nLow, std::max(nHigh, nLow * 2.0));
    const LogAxis y = LogAxis::around(msLow, msHigh);
    auto at = [&](double n, double ms) {
        return QPointF(plot.left() + x.fraction(n) * plot.width(), plot.bottom() - y.fraction(ms) * plot.height());
    };

    // Grid: a vertical line at every N of the sweep, the y axis's 1-2-5 ticks.
    painter.setFont(font(12));
    for (const ScalingRow &row : result.rows) {
        const double px = at(row.spheres, y.low).x();
        painter.setPen(QColor(225, 225, 225));
        painter.drawLine(QPointF(px, plot.top()), QPointF(px, plot.bottom()));
        painter.setPen(Qt::black);
        painter.drawLine(QPointF(px, plot.bottom()), QPointF(px, plot.bottom() + 5));
        painter.drawText(QRectF(px - 40, plot.bottom() + 7, 80, 18), Qt::AlignHCenter, QString::number(row.spheres));
    }
    for (const double ms : y.ticks()) {
        const double py = at(x.low, ms).y();
        painter.setPen(QColor(225, 225, 225));
        painter.drawLine(QPointF(plot.left(), py), QPointF(plot.right(), py));
        painter.setPen(Qt::black);
        painter.drawLine(QPointF(plot.left() - 5, py), QPointF(plot.left(), py));
        painter.drawText(
            QRectF(area.left(), py - 9, marginLeft - 8, 18), Qt::AlignRight | Qt::AlignVCenter, tickLabel(ms));
    }
    painter.setPen(QPen(Qt::black, 1.5));
    painter.drawRect(plot);
    painter.setFont(font(13));
    painter.drawText(QRect(plot.left(), plot.bottom() + 30, plot.width(), 20), Qt::AlignHCenter,
        QStringLiteral("spheres N (log scale)"));
    painter.save();
    painter.translate(area.left() + 18, plot.center().y());
    painter.rotate(-90);
    painter.drawText(
        QRect(-plot.height() / 2, -10, plot.height(), 20), Qt::AlignHCenter, QStringLiteral("ms (log scale)"));
    painter.restore();

    painter.save();
    painter.setClipRect(plot);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setFont(font(11));
    std::vector<QRectF> labels;
    for (const Series &line : series) {
        QPolygonF polyline;
        for (const QPointF &p : line.points)
            polyline << at(p.x(), p.y());
        painter.setPen(QPen(line.colour, 2, line.style));
        painter.setBrush(Qt::NoBrush);
        painter.drawPolyline(polyline);
        for (const QPointF &p : line.points) {
            const QPointF point = at(p.x(), p.y());
            painter.setPen(QPen(line.colour.darker(130), 1));
            painter.setBrush(line.colour);
            painter.drawEllipse(point, 4.5, 4.5);
            drawLabel(painter, point, tickLabel(std::round(p.y())), line.colour.darker(150), labels);
        }
    }
    // Sizes the loader refused: a cross on the raytrace line's level at the top edge.
    painter.setPen(QPen(QColor(0, 114, 178), 2));
    for (const ScalingRow &row : result.rows) {
        if (!row.refusal)
            continue;
        const QPointF p(at(row.spheres, y.low).x(), plot.top() + 16);
        painter.drawLine(p + QPointF(-6, -6), p + QPointF(6, 6));
        painter.drawLine(p + QPointF(-6, 6), p + QPointF(6, -6));
        painter.drawText(QRectF(p.x() - 40, p.y() + 8, 80, 16), Qt::AlignHCenter, QStringLiteral("refused"));
    }
    painter.restore();

    // Legend, in the right margin.
    const int legendLeft = plot.right() + 16;
    int row = plot.top() + 8;
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setFont(font(12));
    for (const Series &line : series) {
        painter.setPen(QPen(line.colour, 2, line.style));
        painter.drawLine(legendLeft, row, legendLeft + 26, row);
        painter.setBrush(line.colour);
        painter.drawEllipse(QPointF(legendLeft + 13, row), 4.0, 4.0);
        painter.setPen(Qt::black);
        painter.drawText(QRect(legendLeft + 34, row - 8, marginRight - 50, 40), Qt::TextWordWrap, line.name);
        row += 44;
    }
    painter.setPen(QPen(QColor(0, 114, 178), 2));
    painter.drawLine(legendLeft + 7, row - 6, legendLeft + 19, row + 6);
    painter.drawLine(legendLeft + 7, row + 6, legendLeft + 19, row - 6);
    painter.setPen(Qt::black);
    painter.drawText(QRect(legendLeft + 34, row - 8, marginRight - 50, 40), Qt::TextWordWrap,
        QStringLiteral("refused by the loader (more spheres than its limit)"));
}

} // namespace

QImage plotBench(const std::vector<SceneResult> &results, const std::string &machine)
{
    const int panels = std::max<int>(1, static_cast<int>(results.size()));
    QImage image(plotPanelWidth, plotPanelHeight * panels, QImage::Format_RGB32);
    image.fill(Qt::white);
    QPainter painter(&image);
    for (std::size_t i = 0; i < results.size(); ++i) {
        const QRect area(0, static_cast<int>(i) * plotPanelHeight, plotPanelWidth, plotPanelHeight);
        drawPanel(painter, area, results[i], machine);
    }
    return image;
}

QImage plotScaling(const ScalingResult &result, const std::string &machine)
{
    QImage image(plotPanelWidth, plotPanelHeight, QImage::Format_RGB32);
    image.fill(Qt::white);
    QPainter painter(&image);
    drawScalingPanel(painter, QRect(0, 0, plotPanelWidth, plotPanelHeight), result, machine);
    return image;
}

Image imageFromQImage(const QImage &source)
{
    const QImage rgb = source.convertToFormat(QImage::Format_RGB32);
    Image image(rgb.width(), rgb.height());
    for (int y = 0; y < rgb.height(); ++y) {
        const QRgb *row = reinterpret_cast<const QRgb *>(rgb.constScanLine(y));
        for (int x = 0; x < rgb.width(); ++x)
            image.set(x, y, glm::vec3(qRed(row[x]), qGreen(row[x]), qBlue(row[x])) / 255.0f);
    }
    return image;
}

} // namespace rt
