// The RayWindow's live accuracy panel (key F2, docs/ray-window.md): the quality keys
// change the shown scene's settings through the scene (as a file would), the panel's
// resolution divides the still frame's traced size, and after each pass the panel
// (window/AccuracyPanel) takes the reference, the frame's PSNR and its time.
//
// The reference is the window's own converged picture: the 32-pass mean at the
// settings the panel was switched on with, kept while the camera stays. The PSNR is
// of the first pass after a change, one frame at the new settings, as --bench renders
// it. Rays per second are the frame's rays, counted by a heatmap pass of a second
// renderer at the same settings and size once per accumulation, over the frame time.
#include "window/RayWindow.h"

#include "gl/RayRenderer.h"
#include "views/ViewColours.h"

#include <QOpenGLContext>

#include <cmath>

namespace rt {

QSize scaledSize(const QSize &size, double scale)
{
    return {std::max(1, static_cast<int>(std::lround(size.width() * scale))),
        std::max(1, static_cast<int>(std::lround(size.height() * scale)))};
}

QualitySettings RayWindow::quality() const
{
    QualitySettings q = qualityOf(m_scene);
    q.resolutionDivisor = m_resolutionDivisor;
    return q;
}

void RayWindow::setQuality(const QualitySettings &quality)
{
    const Scene changed = withQuality(m_scene, quality);
    m_resolutionDivisor = quality.resolutionDivisor;
    if (qualityOf(changed) != qualityOf(m_scene))
        showScene(changed, m_scenePath, QString());
    else if (m_renderer)
        m_renderer->restartAccumulation();
    renderLater();
}

void RayWindow::changeQuality(QualitySettings (*step)(QualitySettings, int), int direction)
{
    setQuality(step(quality(), direction));
    // The panel, when on, shows the settings already; a message would cover it on a small window.
    if (m_accuracyVisible)
        return;
    const QualitySettings q = quality();
    showMessage(tr("max depth %1, queue %2, min power %3, %4 light samples, %5 spp, resolution 1/%6")
                    .arg(q.render.maxDepth)
                    .arg(q.render.queueSize)
                    .arg(q.render.minPower, 0, 'g', 3)
                    .arg(q.lightSamples)
                    .arg(q.render.samplesPerPixel)
                    .arg(q.resolutionDivisor));
}

void RayWindow::setAccuracyVisible(bool visible)
{
    m_accuracyVisible = visible;
    m_resolutionDivisor = 1;
    if (visible) {
        // The reference is traced at the settings shown now, at full resolution.
        m_accuracy.start(quality(), m_camera.camera());
    } else if (m_countRenderer) {
        makeCurrent();
        m_countRenderer.reset();
        doneCurrent();
    }
    if (m_renderer)
        m_renderer->restartAccumulation();
    renderLater();
}

QSize RayWindow::stillRenderSize() const
{
    return scaledSize(size() * devicePixelRatio(), 1.0 / m_resolutionDivisor);
}

long long RayWindow::countFrameRays(int width, int height)
{
    if (!m_countRenderer) {
        QOpenGLContext *ctx = QOpenGLContext::currentContext();
        m_countRenderer = std::make_unique<RayRenderer>(
            [ctx](const char *n) { return reinterpret_cast<rt::GlProc>(ctx->getProcAddress(n)); });
        m_countRenderer->setView(FrameView::Heatmap);
    }
    m_countRenderer->setEffects(m_renderer->effects());
    Scene shown = m_scene;
    shown.camera = m_camera.camera();
    m_countRenderer->setScene(shown);
    return rt::heatmapTotals(m_countRenderer->renderImage(width, height)).total();
}

void RayWindow::measureAccuracy(bool timed)
{
    // Only still frames of the picture count: a moving frame is the governor's, a
    // teaching view's data is no picture.
    if (!m_accuracyVisible || isMoving() || frameView() != FrameView::Shaded || m_split >= 0.0)
        return;
    const Camera camera = m_camera.camera();
    const QualitySettings shown = quality();
    const int passes = accumulatedPasses();
    try {
        if (!m_accuracy.isReferenceFor(camera)) {
            if (shown == m_accuracy.referenceSettings() && passes >= convergedPasses)
                m_accuracy.setReference(m_renderer->accumulatedImage(), camera);
            else
                m_accuracy.clearReference();
        }
        if (passes == 1) {
            m_raysPerFrame = countFrameRays(m_renderSize.width(), m_renderSize.height());
            m_accuracy.measureFrame(shown, m_renderer->accumulatedImage());
        }
    } catch (const std::exception &e) {
        showError(QString::fromStdString(e.what()));
        return;
    }
    if (timed)
        m_accuracy.measureTime(m_lastFrameMs, m_raysPerFrame);
}

QStringList RayWindow::accuracySection() const
{
    if (!m_accuracyVisible)
        return {};
    QStringList lines = m_accuracy.lines(quality(), accumulatedPasses(), convergedPasses);
    if (!m_accuracy.hasReference() && quality() != m_accuracy.referenceSettings())
        lines.back() = tr("reference: none for this view; F2 twice takes one at the settings shown");
    return lines;
}

} // namespace rt
