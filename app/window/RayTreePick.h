// RayTreePick: the window's picked pixel and its ray tree (key Y, then a click;
// docs/ray-window.md, "A pixel's rays"). Pure (no GL), so tests reach it without a window.
//
// The tree is traced by the CPU reference (reference/RayTreeRecorder) through the camera
// shown at the click, at the window's logical size, and kept as world-space segments: it
// stays where it is while the view orbits, zooms and flies. A change of the scene's
// settings traces the same pixel through the same camera again.
#pragma once

#include "raytree/RaySegments.h"
#include "reference/RayTree.h"
#include "scene/Effects.h"
#include "scene/Scene.h"

#include <QPoint>
#include <QSize>
#include <QStringList>

#include <optional>
#include <vector>

namespace rt {

class RayTreePick {
public:
    // Armed: the next click picks a pixel.
    void arm() { m_armed = true; }
    bool isArmed() const { return m_armed; }
    // Forgets the tree and the pick.
    void clear();

    // Traces the pixel under `position` (logical pixels) of a window of `logicalSize`
    // showing `shown` (at its time, with the camera shown) with `effects` off; disarms.
    // False when the position lies outside the window.
    bool pick(const QPointF &position, const QSize &logicalSize, const Scene &shown, const Effects &effects);
    // The picked pixel again in `scene` (the new settings), through the camera it was picked
    // with; nothing without a tree.
    void retrace(const Scene &scene, const Effects &effects);

    bool hasTree() const { return m_tree.has_value(); }
    const reference::RayTree &tree() const { return *m_tree; }
    const std::vector<RaySegment> &segments() const { return m_segments; }
    // The camera and window size the tree was traced through.
    const Camera &pickCamera() const { return m_camera; }
    QSize pickSize() const { return m_size; }
    QPoint pixel() const { return m_pixel; }
    // The panel's lines (window/RayTreePanel), made with the tree from the scene it was traced in.
    const QStringList &panelLines() const { return m_panelLines; }

private:
    void trace(const Scene &scene, const Effects &effects);

    bool m_armed = false;
    QPoint m_pixel;
    QSize m_size;
    Camera m_camera;
    std::optional<reference::RayTree> m_tree;
    std::vector<RaySegment> m_segments;
    QStringList m_panelLines;
};

} // namespace rt
