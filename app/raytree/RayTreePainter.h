// Draws a ray tree's segments (raytree/RaySegments) over a picture with a QPainter, each
// projected through the camera shown now (raytree/ViewProjection): the window draws it over
// the traced frame, --render --ray-tree over the written image, with this one code.
//
// Each kind of ray has its colour (rayColour); a ray's opacity follows its power, so that the
// rays that matter to the pixel stand out; a ray that leaves for the sky ends in an arrow, a
// blocked shadow ray in a cross where it is blocked.
#pragma once

#include "raytree/RaySegments.h"
#include "scene/Scene.h"

#include <QColor>

#include <vector>

class QPainter;
class QImage;

namespace rt {

struct Image;

// The colour of a kind of ray (opaque; rayOpacity makes it fainter).
QColor rayColour(reference::RayKind kind, bool blocked);
// The opacity a ray of `power` is drawn with: 1 for the primary ray, never below a quarter
// so that a weak ray is still seen.
double rayOpacity(double power);

class RayTreePainter {
public:
    // Line width in the painter's units (the window's logical pixels, an image's pixels).
    static constexpr double lineWidth = 2.0;

    explicit RayTreePainter(const std::vector<RaySegment> &segments);

    // Draws every segment onto painter, whose units are those of a width x height image seen
    // through camera.
    void paint(QPainter &painter, const Camera &camera, double width, double height) const;

private:
    std::vector<RaySegment> m_segments;
};

// The tree drawn over a rendered image (linear values, as the file will hold them): the
// drawing is painted into a transparent layer the image's size and laid over it.
void drawRayTreeOver(Image &image, const std::vector<RaySegment> &segments, const Camera &camera);

} // namespace rt
