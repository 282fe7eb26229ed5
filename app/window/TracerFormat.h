// The surface format the RayWindow asks for: the highest of the tracer's OpenGL versions
// (glcore/GlVersion: 4.5, then 4.1, core profile) that the display gives, found by
// probing with throwaway contexts before the window opens.
#pragma once

#include "glcore/GlVersion.h"

#include <QString>
#include <QSurfaceFormat>

namespace rt {

// Core profile at `version`; QPainter draws the overlay on the same context.
QSurfaceFormat tracerSurfaceFormat(GlVersion version);

struct TracerFormatChoice {
    QSurfaceFormat format; // what to ask for (the first version tried where none works)
    GlVersion got; // the version the probe's context had
    QString refusal; // empty when `got` runs the tracer, else glVersionRefusal's message
};

// Needs a QGuiApplication. Asks for each of tracerContextVersions in turn and takes the
// first whose context is created at OpenGL 4.1 or later.
TracerFormatChoice chooseTracerFormat();

} // namespace rt
