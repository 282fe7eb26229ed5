// RayTreePanel: what the window's ray-tree panel says (key Y; docs/ray-window.md): a
// heading, one line per ray in the order the queue met them (kind, depth, power, what it
// met, distance, the Fresnel split, dropped and why, its contribution), and the sum of the
// contributions, which is the pixel's value. Translated in the context "rt::RayTreePanel".
#pragma once

#include "reference/RayTree.h"
#include "scene/Scene.h"

#include <QCoreApplication>
#include <QStringList>

namespace rt {

class RayTreePanel {
    Q_DECLARE_TR_FUNCTIONS(rt::RayTreePanel)
public:
    // Rows listed at most; the rest are counted in one line (raytrace --explain prints them all).
    static constexpr int maxRows = 32;

    static QStringList lines(const reference::RayTree &tree, const Scene &scene);

private:
    static QString kindName(reference::RayKind kind);
    static QString dropReason(reference::RayDrop why);
    static QString metText(const reference::RayRecord &ray, const Scene &scene);
    static QString rowText(const reference::RayRecord &ray, const Scene &scene, bool samples);
};

} // namespace rt
