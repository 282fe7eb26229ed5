// bench.png: error against time, drawn with QPainter. One panel per scene, stacked:
// x the ms per frame, y the RMSE against the converged reference (both log scales; the
// right axis gives the same height as PSNR), one polyline per knob through its points
// with their values, the scene's own setting boxed, and the Pareto front as a staircase.
//
// scaling.png (plotScaling): ms per frame against the number of spheres, both on log
// scales: the tracer's warm frame, its first frame and POV-Ray's trace time, refused sizes
// marked along the top.
//
// Text needs a QGuiApplication (its font database); runBench makes one.
#pragma once

#include "bench/BenchRunner.h"
#include "bench/ScalingSweep.h"
#include "image/Image.h"

#include <QImage>

#include <string>
#include <vector>

namespace rt {

constexpr int plotPanelWidth = 1000, plotPanelHeight = 700;

// plotPanelWidth x (plotPanelHeight * number of scenes). machine goes under each title.
QImage plotBench(const std::vector<SceneResult> &results, const std::string &machine);

// plotPanelWidth x plotPanelHeight.
QImage plotScaling(const ScalingResult &result, const std::string &machine);

// The plot as an rt::Image, for writeImage: every image file goes through OpenImageIO.
Image imageFromQImage(const QImage &source);

} // namespace rt
