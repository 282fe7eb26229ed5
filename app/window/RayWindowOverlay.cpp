// What the RayWindow's overlays say: the info overlay, section by section, the F1 help
// (from the key table) and the messages at the bottom. The layout is ui/OverlayPainter's.
#include "window/RayWindow.h"

#include "gl/RayRenderer.h"
#include "glcore/GlVersion.h"
#include "shader/ShaderSource.h"
#include "ui/OverlayPainter.h"

#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QPainter>

namespace rt {

void RayWindow::setOverlayVisible(bool visible)
{
    m_overlayVisible = visible;
    renderLater();
}

namespace {

// Lines a scene's description may wrap to on screen (infoLines() has it whole).
constexpr int descriptionLines = 3;
// The info panels' widest, in logical pixels: in a 640x480 window the default lines
// cover at most a third of the picture (tests/test_ray_window_overlay), the right of it
// stays clear.
constexpr int infoPanelWidth = 480;
// The accuracy panel's text, apart from the info overlay's white (tests look for it).
const QColor accuracyTextColour(255, 230, 140);

} // namespace

// The scene gallery: the sample's own title and description (its extra object), with
// the file name.
QStringList RayWindow::gallerySection() const
{
    QStringList lines;
    const QString title = QString::fromStdString(m_scene.title);
    lines << (title.isEmpty() ? sceneName() : tr("%1 (%2)").arg(title, sceneName()));
    if (!m_scene.description.empty())
        lines << QString::fromStdString(m_scene.description);
    return lines;
}

QStringList RayWindow::frameSection() const
{
    const QString state = isMoving() ? tr("moving") : isConverged() ? tr("converged, idle") : tr("refining");
    return {
        tr("%1 ms/frame   pass %2/%3 (%4)")
            .arg(m_lastFrameMs, 0, 'f', 1)
            .arg(accumulatedPasses())
            .arg(convergedPasses)
            .arg(state),
        tr("traced %1x%2 of %3x%4 (scale %5), budget %6 ms while moving")
            .arg(m_renderSize.width())
            .arg(m_renderSize.height())
            .arg(m_deviceSize.width())
            .arg(m_deviceSize.height())
            .arg(m_renderScale, 0, 'f', 2)
            .arg(m_governor.budgetMs(), 0, 'f', 0),
    };
}

QStringList RayWindow::settingsSection() const
{
    QStringList features;
    if (m_renderer)
        for (const std::string &name : m_renderer->features().names())
            features << QString::fromStdString(name);
    const RenderSettings &render = m_scene.render;
    QString shading = tr("%1, max depth %2, %3 spp")
                          .arg(render.shading == Shading::Phong ? tr("Phong only") : tr("ray tracing"))
                          .arg(render.maxDepth)
                          .arg(render.samplesPerPixel);
    // The tracer needs OpenGL 4.1 core and compiles nothing out there: its one GLSL
    // dialect is 4.10's, whatever version the context has (glcore/GlVersion). On the
    // shading line, so that the default lines stay within a third of the window.
    if (m_renderer)
        shading += QStringLiteral(" \u00b7 ")
            + tr("OpenGL %1 core, GLSL %2")
                  .arg(QString::fromStdString(glVersionText(parseGlVersion(m_renderer->glVersion()))))
                  .arg(tracerGlslVersion);
    return {
        shading,
        (m_specialize ? tr("shader: %1") : tr("shader, every effect (--no-specialize): %1"))
            .arg(features.join(QLatin1Char(' '))),
    };
}

// A moving scene's clock (Space pauses it); nothing for a still scene.
QStringList RayWindow::animationSection() const
{
    if (!isAnimated())
        return {};
    return {tr("t = %1 s, %2 (Space)")
                .arg(m_animation.time(), 0, 'f', 3)
                .arg(m_animation.isPaused() ? tr("paused") : tr("running"))};
}

QVector<OverlayPanel> RayWindow::infoPanels() const
{
    QVector<OverlayPanel> panels;
    if (m_helpVisible)
        return panels;
    if (m_overlayVisible) {
        panels.append({gallerySection(), Qt::white, descriptionLines, infoPanelWidth});
        panels.append({frameSection() + settingsSection() + animationSection() + viewSection() + splitSection()
                + QStringList {tr("F1 help")},
            Qt::white, 0, infoPanelWidth});
    }
    // The accuracy panel has its own key (F2): it shows with the info overlay folded too.
    panels.append({accuracySection(), accuracyTextColour, 0, 0});
    return panels;
}

QStringList RayWindow::infoLines() const
{
    QStringList lines;
    for (const OverlayPanel &panel : infoPanels())
        lines << panel.lines;
    return lines;
}

void RayWindow::paintOverlay()
{
    m_drawnOverlay = {};
    if (!m_overlayVisible && !m_helpVisible && !m_accuracyVisible && m_error.isEmpty() && m_message.isEmpty())
        return;
    // The renderer uploads tightly packed images (unpack alignment 1); QPainter's glyph
    // cache uploads rows padded to 4 bytes and assumes GL's default, or text comes out
    // sheared.
    context()->functions()->glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    QPainter painter(this);
    OverlayPainter overlay(painter, QRect(QPoint(0, 0), size()).adjusted(8, 8, -8, -8));
    if (m_helpVisible)
        overlay.addTop({helpLines()});
    for (const OverlayPanel &panel : infoPanels())
        overlay.addTop(panel);
    QStringList bottom;
    if (!m_message.isEmpty())
        bottom << m_message;
    if (!m_error.isEmpty())
        bottom << m_error.split(QLatin1Char('\n'));
    overlay.addBottom({bottom, m_error.isEmpty() ? QColor(Qt::white) : QColor(255, 110, 100)});
    m_drawnOverlay = overlay.layout();
    if (m_overlayVisible && !m_helpVisible)
        paintHeatmapLegend(painter);
}

} // namespace rt
