// The RayWindow's split comparison (key X): left of a draggable divider the design
// document's Phong mode (render.shading "phong", §5.6: the local term of the first hit,
// its formula unchanged), right of it ray tracing, of the same view. A second renderer
// traces the Phong side beside the first, pass for pass; each shows its own columns.
#include "window/RayWindow.h"

#include "gl/RayRenderer.h"

#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QPainter>

#include <algorithm>
#include <cmath>

namespace rt {

namespace {

// How near the divider (logical pixels) a press grabs it rather than orbiting.
constexpr double dividerGrabPixels = 6.0;
// The divider stays this far inside the frame, so it can always be grabbed again.
constexpr double dividerMargin = 0.02;

} // namespace

void RayWindow::setSplit(double position)
{
    const bool starts = m_split < 0.0 && position >= 0.0;
    m_split = position < 0.0 ? -1.0 : std::clamp(position, dividerMargin, 1.0 - dividerMargin);
    // Both sides start together: the same pass count, the same refinement on each.
    if (starts && m_renderer)
        m_renderer->restartAccumulation();
    if (m_split < 0.0 && m_phongRenderer) {
        makeCurrent();
        m_phongRenderer.reset();
        doneCurrent();
    }
    renderLater();
}

void RayWindow::toggleSplit()
{
    setSplit(m_split < 0.0 ? 0.5 : -1.0);
    showMessage(m_split < 0.0 ? tr("split comparison off") : tr("split: Phong only | ray tracing"));
}

void RayWindow::traceSplitPass(int renderWidth, int renderHeight)
{
    if (m_split < 0.0)
        return;
    if (!m_phongRenderer) {
        QOpenGLContext *ctx = QOpenGLContext::currentContext();
        m_phongRenderer = std::make_unique<RayRenderer>(
            [ctx](const char *n) { return reinterpret_cast<rt::GlProc>(ctx->getProcAddress(n)); });
        m_phongStale = true;
    }
    if (m_phongStale) {
        Scene phong = m_scene;
        phong.render.shading = Shading::Phong;
        phong.camera = m_camera.camera();
        m_phongRenderer->setScene(phong, m_specialize);
        m_phongStale = false;
    } else if (m_renderer->accumulatedPasses() == 0) {
        // The ray-traced side starts again (a new camera): so does this one.
        m_phongRenderer->setCamera(m_camera.camera());
    }
    m_phongRenderer->drawProgressive(
        defaultFramebufferObject(), m_deviceSize.width(), m_deviceSize.height(), renderWidth, renderHeight);
}

void RayWindow::showSplitPart()
{
    if (m_split >= 0.0 && m_phongRenderer)
        m_phongRenderer->showAccumulation(
            defaultFramebufferObject(), m_deviceSize.width(), m_deviceSize.height(), 0.0, m_split);
}

void RayWindow::paintSplitDivider()
{
    if (m_split < 0.0)
        return;
    context()->functions()->glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    QPainter painter(this);
    const int x = static_cast<int>(std::lround(m_split * width()));
    painter.fillRect(QRect(x - 1, 0, 2, height()), QColor(255, 255, 255, 200));
}

QStringList RayWindow::splitSection() const
{
    if (m_split < 0.0)
        return {};
    return {tr("split: left Phong only (document 5.6), right ray tracing; drag the divider"),
        tr("Phong only is the local term of the first hit times phong_factor, and no ray leaves it: a mirror or "
           "glass ball (phong_factor 0) has no local term there and is black, a partly local one is dimmed")};
}

bool RayWindow::splitMousePress(QMouseEvent *ev)
{
    if (m_split < 0.0 || m_tracking || ev->button() != Qt::LeftButton)
        return false;
    if (std::abs(ev->localPos().x() - m_split * width()) > dividerGrabPixels)
        return false;
    m_draggingSplit = true;
    return true;
}

bool RayWindow::splitMouseMove(QMouseEvent *ev)
{
    if (!m_draggingSplit)
        return false;
    setSplit(ev->localPos().x() / std::max(1, width()));
    return true;
}

bool RayWindow::splitMouseRelease(QMouseEvent *ev)
{
    if (!m_draggingSplit || ev->button() != Qt::LeftButton)
        return false;
    m_draggingSplit = false;
    return true;
}

} // namespace rt
