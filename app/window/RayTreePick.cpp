#include "window/RayTreePick.h"

#include "reference/RayTreeRecorder.h"
#include "window/RayTreePanel.h"

#include <cmath>

namespace rt {

void RayTreePick::clear()
{
    m_armed = false;
    m_tree.reset();
    m_segments.clear();
    m_panelLines.clear();
}

bool RayTreePick::pick(const QPointF &position, const QSize &logicalSize, const Scene &shown, const Effects &effects)
{
    m_armed = false;
    const QPoint pixel(static_cast<int>(std::floor(position.x())), static_cast<int>(std::floor(position.y())));
    if (pixel.x() < 0 || pixel.y() < 0 || pixel.x() >= logicalSize.width() || pixel.y() >= logicalSize.height())
        return false;
    m_pixel = pixel;
    m_size = logicalSize;
    m_camera = shown.camera;
    trace(shown, effects);
    return true;
}

void RayTreePick::retrace(const Scene &scene, const Effects &effects)
{
    if (!m_tree)
        return;
    Scene traced = scene;
    traced.camera = m_camera;
    trace(traced, effects);
}

void RayTreePick::trace(const Scene &scene, const Effects &effects)
{
    m_tree = reference::RayTreeTracer(scene, m_size.width(), m_size.height(), effects).trace(m_pixel.x(), m_pixel.y());
    m_segments = raySegments(*m_tree, skyLengthFor(m_camera));
    m_panelLines = RayTreePanel::lines(*m_tree, scene);
}

} // namespace rt
