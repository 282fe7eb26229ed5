// AccuracyPanel: the window's live accuracy panel (key F2, docs/ray-window.md), the
// --bench trade-off on the user's own view. It holds the quality settings the keys step
// (max_depth, queue_size, min_power, light samples, samples per pixel, resolution), a
// converged reference image of the view (the window's own 32-pass mean at the scene's
// settings) and the last frame's measurements: its time, its rays per second and its
// PSNR against the reference. It draws nothing: lines() is what the overlay shows.
// Pure (no GL), so tests reach it without a window.
#pragma once

#include "image/Image.h"
#include "scene/Scene.h"

#include <QCoreApplication>
#include <QStringList>

#include <optional>

namespace rt {

// The settings the panel steps. Light samples is one value for every area light
// (radius > 0; a point light casts one shadow ray whatever it says); resolution is the
// divisor of the traced size (1: full, 2: half each way, ...).
struct QualitySettings {
    RenderSettings render;
    int lightSamples = 1;
    int resolutionDivisor = 1;
    bool operator==(const QualitySettings &other) const;
    bool operator!=(const QualitySettings &other) const { return !(*this == other); }
};

// The scene's own settings (the largest samples of its area lights), at full resolution.
QualitySettings qualityOf(const Scene &scene);
// The scene with the settings applied (the divisor is the window's, not the scene's).
Scene withQuality(Scene scene, const QualitySettings &quality);

// One key press of each setting, up (+1) or down (-1): integers double or halve, within
// scene/RenderSettingRanges.h (max_depth steps by one); min_power steps by a factor of
// ten from minPowerLowest to minPowerHighest; the resolution divisor doubles or halves in 1..8.
namespace qualityStep {
constexpr double minPowerLowest = 1e-5; // the lowest step (0, never cut, is the file's to say)
constexpr double minPowerHighest = 1.0; // primary rays start at power 1 and none gains any
constexpr int maxResolutionDivisor = 8;
QualitySettings maxDepth(QualitySettings q, int direction);
QualitySettings queueSize(QualitySettings q, int direction);
QualitySettings minPower(QualitySettings q, int direction);
QualitySettings lightSamples(QualitySettings q, int direction);
QualitySettings samplesPerPixel(QualitySettings q, int direction);
QualitySettings resolution(QualitySettings q, int direction);
} // namespace qualityStep

class AccuracyPanel {
    Q_DECLARE_TR_FUNCTIONS(rt::AccuracyPanel)
public:
    // Starts over for a view at the given reference settings: no reference image yet.
    void start(const QualitySettings &referenceSettings, const Camera &camera);
    const QualitySettings &referenceSettings() const { return m_referenceSettings; }
    // Whether the reference is of this view (a moved camera needs a new one).
    bool isReferenceFor(const Camera &camera) const;
    bool hasReference() const { return !m_reference.empty(); }
    // The converged mean at the reference settings, at the full (device) size.
    void setReference(const Image &converged, const Camera &camera);
    void clearReference() { m_reference = {}; }
    const Image &reference() const { return m_reference; }

    // One frame at the settings shown: its PSNR against the reference (a frame at a
    // lower resolution is enlarged to the reference's size, pixel for pixel, as the
    // window shows it); without a reference no PSNR.
    void measureFrame(const QualitySettings &settings, const Image &frame);
    // The frame's time and the rays it traced (counted once per settings).
    void measureTime(double frameMs, long long raysPerFrame);

    std::optional<double> psnr() const { return m_psnr; }
    double frameMs() const { return m_frameMs; }
    long long raysPerFrame() const { return m_rays; }
    // Rays traced per second of frame time; 0 before a frame was timed.
    double raysPerSecond() const;
    const QualitySettings &measuredSettings() const { return m_measured; }

    // What the overlay shows (translated), with the keys for each setting.
    QStringList lines(const QualitySettings &current, int referencePasses, int convergedPasses) const;

private:
    QualitySettings m_referenceSettings, m_measured;
    Camera m_camera;
    Image m_reference;
    std::optional<double> m_psnr;
    double m_frameMs = 0.0;
    long long m_rays = 0;
};

// frame enlarged to width x height by repeating its pixels (width and height multiples
// of frame's size or not: each target pixel takes the source pixel it falls in).
Image enlargeNearest(const Image &frame, int width, int height);

} // namespace rt
