// The RayWindow's picked pixel (key Y, then a click; docs/ray-window.md, "A pixel's rays"):
// the tree is window/RayTreePick's, its drawing raytree/RayTreePainter's (the one --render
// --ray-tree uses), the panel's text window/RayTreePanel's, laid out by ui/OverlayPainter
// in the right part of the window.
#include "window/RayWindow.h"

#include "gl/RayRenderer.h"
#include "motion/SceneAtTime.h"
#include "raytree/RayTreePainter.h"
#include "ui/OverlayPainter.h"

#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QPainter>

namespace rt {

namespace {

// The panel's share of the window's width, on the right; its text colour.
constexpr double panelWidthShare = 0.5;
const QColor panelTextColour(190, 235, 255);

} // namespace

void RayWindow::toggleRayTreePick()
{
    if (m_rayTree.isArmed() || m_rayTree.hasTree()) {
        m_rayTree.clear();
        renderLater();
        return;
    }
    m_rayTree.arm();
    showMessage(tr("click a pixel to see its rays (Y: cancel)"));
}

void RayWindow::pickRayTree(const QPointF &position)
{
    Scene shown = motion::sceneAtTime(m_scene, m_animation.time());
    shown.camera = m_camera.camera();
    try {
        if (!m_rayTree.pick(position, size(), shown, m_renderer ? m_renderer->effects() : Effects {}))
            return;
    } catch (const std::exception &e) {
        m_rayTree.clear();
        showError(QString::fromStdString(e.what()));
        return;
    }
    const QPoint pixel = m_rayTree.pixel();
    showMessage(tr("rays of pixel %1,%2").arg(pixel.x()).arg(pixel.y()));
}

void RayWindow::retraceRayTree(bool sameScene)
{
    if (!m_rayTree.hasTree())
        return;
    // Another scene has another tree: the pick is forgotten.
    if (!sameScene) {
        m_rayTree.clear();
        return;
    }
    try {
        m_rayTree.retrace(
            motion::sceneAtTime(m_scene, m_animation.time()), m_renderer ? m_renderer->effects() : Effects {});
    } catch (const std::exception &e) {
        m_rayTree.clear();
        showError(QString::fromStdString(e.what()));
    }
}

void RayWindow::paintRayTree()
{
    if (!m_rayTree.hasTree())
        return;
    // QPainter's glyph cache wants GL's default unpack alignment (see paintOverlay).
    context()->functions()->glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    QPainter painter(this);
    // Logical pixels: the units the tree was picked in and the camera's image plane spans.
    RayTreePainter(m_rayTree.segments()).paint(painter, m_camera.camera(), width(), height());
    if (m_helpVisible)
        return;
    const int left = static_cast<int>(width() * (1.0 - panelWidthShare));
    OverlayPainter panel(painter, QRect(QPoint(left, 0), QPoint(width(), height())).adjusted(8, 8, -8, -8));
    OverlayPanel rays;
    rays.lines = m_rayTree.panelLines();
    rays.textColor = panelTextColour;
    panel.addTop(rays);
}

} // namespace rt
