// The RayWindow's teaching views and effect toggles (docs/views.md): V steps through the
// views, F5-F8 switch reflection, refraction, shadows and the local term. The renderer
// traces a view's raw data; here it is made into a picture (views/ViewColours), drawn
// over the frame, and the heatmap's legend and totals are added to the overlay.
#include "window/RayWindow.h"

#include "gl/RayRenderer.h"
#include "ui/OverlayPainter.h"
#include "views/ViewColours.h"

#include <QCoreApplication>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QPainter>

#include <algorithm>
#include <array>
#include <cmath>

namespace rt {

namespace {

constexpr std::array<FrameView, 5> viewOrder {
    FrameView::Shaded, FrameView::Heatmap, FrameView::Normals, FrameView::Depth, FrameView::ObjectId};

// An 8-bit picture of a linear image, clamped, rounded to the nearest level (as a PNG
// screenshot would store it).
QImage toQImage(const Image &image)
{
    QImage picture(image.width, image.height, QImage::Format_RGB888);
    for (int y = 0; y < image.height; ++y) {
        uchar *row = picture.scanLine(y);
        for (int x = 0; x < image.width; ++x) {
            const glm::vec3 c = image.at(x, y);
            for (int k = 0; k < 3; ++k)
                row[3 * x + k] = static_cast<uchar>(std::lround(std::clamp(c[k], 0.0f, 1.0f) * 255.0f));
        }
    }
    return picture;
}

} // namespace

QString RayWindow::viewName(FrameView view)
{
    switch (view) {
    case FrameView::Shaded:
        return tr("picture");
    case FrameView::Heatmap:
        return tr("cost heatmap (rays per pixel)");
    case FrameView::Normals:
        return tr("normals");
    case FrameView::Depth:
        return tr("depth");
    case FrameView::ObjectId:
        return tr("object id");
    }
    return {};
}

void RayWindow::setFrameView(FrameView view)
{
    if (!m_renderer || view == m_renderer->view())
        return;
    makeCurrent();
    try {
        m_renderer->setView(view);
    } catch (const std::exception &e) {
        doneCurrent();
        showError(QString::fromStdString(e.what()));
        return;
    }
    doneCurrent();
    m_timeNextFrame = false; // a new program: LLVM compiles it on the first draw
    showMessage(tr("view: %1").arg(viewName(view)));
    renderLater();
}

FrameView RayWindow::frameView() const
{
    return m_renderer ? m_renderer->view() : FrameView::Shaded;
}

void RayWindow::stepView()
{
    const auto at = std::find(viewOrder.begin(), viewOrder.end(), frameView());
    setFrameView(at + 1 == viewOrder.end() || at == viewOrder.end() ? viewOrder.front() : *(at + 1));
}

const Effects &RayWindow::effects() const
{
    static const Effects allOn;
    return m_renderer ? m_renderer->effects() : allOn;
}

void RayWindow::toggleEffect(bool Effects::*effect, const char *name)
{
    if (!m_renderer)
        return;
    Effects effects = m_renderer->effects();
    effects.*effect = !(effects.*effect);
    makeCurrent();
    try {
        m_renderer->setEffects(effects);
    } catch (const std::exception &e) {
        doneCurrent();
        showError(QString::fromStdString(e.what()));
        return;
    }
    doneCurrent();
    m_timeNextFrame = false; // a new program: LLVM compiles it on the first draw
    retraceRayTree(true);
    const QString label = QCoreApplication::translate("rt::RayWindow", name);
    showMessage(effects.*effect ? tr("%1 on").arg(label) : tr("%1 off").arg(label));
    renderLater();
}

void RayWindow::paintViewPicture()
{
    if (frameView() == FrameView::Shaded)
        return;
    const Image data = m_renderer->accumulatedImage();
    if (data.empty())
        return;
    if (frameView() == FrameView::Heatmap)
        m_heatmapTotals = rt::heatmapTotals(data);
    const QImage picture = toQImage(colourView(frameView(), data));
    // Tightly packed rows of 3 bytes: see paintOverlay on QPainter's texture uploads.
    context()->functions()->glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    QPainter painter(this);
    painter.setRenderHint(QPainter::SmoothPixmapTransform, frameView() != FrameView::ObjectId);
    painter.drawImage(QRect(QPoint(0, 0), size()), picture);
}

QStringList RayWindow::viewSection() const
{
    QStringList lines;
    const FrameView view = frameView();
    if (view != FrameView::Shaded)
        lines << tr("view: %1 (V: next view)").arg(viewName(view));
    if (view == FrameView::Heatmap) {
        // The mean over the passes so far: the counts of one pass change only where the
        // jittered samples land elsewhere.
        lines << tr("rays this frame: %1 queue + %2 shadow = %3; costliest pixel %4")
                     .arg(m_heatmapTotals.queueRays)
                     .arg(m_heatmapTotals.shadowRays)
                     .arg(m_heatmapTotals.total())
                     .arg(m_heatmapTotals.maxRaysPerPixel);
    }
    QStringList off;
    for (const std::string &name : effectsOff(effects()))
        off << QString::fromStdString(name);
    if (!off.isEmpty())
        lines << tr("effects off: %1 (F5-F8)").arg(off.join(QStringLiteral(", ")));
    return lines;
}

void RayWindow::paintHeatmapLegend(QPainter &painter) const
{
    if (frameView() != FrameView::Heatmap)
        return;
    // A bar of the ramp in the bottom-right corner, 0 rays at the left, the frame's
    // costliest pixel at the right, with the counts the ramp's quarters stand for.
    const int barWidth = std::min(240, width() / 3), barHeight = 12;
    const QRect bar(width() - barWidth - 12, height() - barHeight - 28, barWidth, barHeight);
    painter.fillRect(bar.adjusted(-6, -6, 6, 24), QColor(0, 0, 0, 160));
    for (int x = 0; x < bar.width(); ++x) {
        const glm::vec3 c = heatRamp(static_cast<double>(x) / (bar.width() - 1));
        painter.fillRect(QRect(bar.left() + x, bar.top(), 1, bar.height()), QColor::fromRgbF(c.r, c.g, c.b));
    }
    QFont font = painter.font();
    font.setPixelSize(OverlayPainter::pixelSize - 2);
    painter.setFont(font);
    painter.setPen(Qt::white);
    const int top = m_heatmapTotals.maxRaysPerPixel;
    for (int quarter = 0; quarter <= 4; ++quarter) {
        // The count at ramp position p: the inverse of log(1 + n) / log(1 + top).
        const double rays = std::expm1(quarter / 4.0 * std::log1p(top));
        const int x = bar.left() + quarter * (bar.width() - 1) / 4;
        const QString label = QString::number(rays, 'f', rays < 10 && quarter > 0 && quarter < 4 ? 1 : 0);
        const int labelWidth = painter.fontMetrics().horizontalAdvance(label);
        painter.drawText(
            std::clamp(x - labelWidth / 2, bar.left(), bar.right() - labelWidth), bar.bottom() + 16, label);
    }
}

} // namespace rt
