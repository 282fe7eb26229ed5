// The live accuracy panel's settings, steps and measurements (AccuracyPanel.h).
#include "window/AccuracyPanel.h"

#include "image/ImageCompare.h"
#include "scene/RenderSettingRanges.h"

#include <algorithm>
#include <cmath>

namespace rt {

namespace {

// Doubles (direction > 0) or halves a count, kept in range.
int stepCount(int value, int direction, const IntRange &range)
{
    return range.clamp(direction > 0 ? value * 2 : value / 2);
}

bool sameCamera(const Camera &a, const Camera &b)
{
    return a.position == b.position && a.target == b.target && a.up == b.up && a.fovYDegrees == b.fovYDegrees;
}

} // namespace

bool QualitySettings::operator==(const QualitySettings &other) const
{
    const RenderSettings &a = render, &b = other.render;
    return a.maxDepth == b.maxDepth && a.queueSize == b.queueSize && a.minPower == b.minPower
        && a.samplesPerPixel == b.samplesPerPixel && a.shading == b.shading && lightSamples == other.lightSamples
        && resolutionDivisor == other.resolutionDivisor;
}

QualitySettings qualityOf(const Scene &scene)
{
    QualitySettings quality;
    quality.render = scene.render;
    for (const Light &light : scene.lights)
        if (light.radius > 0.0)
            quality.lightSamples = std::max(quality.lightSamples, light.samples);
    return quality;
}

Scene withQuality(Scene scene, const QualitySettings &quality)
{
    scene.render = quality.render;
    for (Light &light : scene.lights)
        if (light.radius > 0.0)
            light.samples = quality.lightSamples;
    return scene;
}

namespace qualityStep {

QualitySettings maxDepth(QualitySettings q, int direction)
{
    q.render.maxDepth = renderRange::maxDepth.clamp(q.render.maxDepth + (direction > 0 ? 1 : -1));
    return q;
}

QualitySettings queueSize(QualitySettings q, int direction)
{
    q.render.queueSize = stepCount(q.render.queueSize, direction, renderRange::queueSize);
    return q;
}

QualitySettings minPower(QualitySettings q, int direction)
{
    // A power of ten away, rounded to one, so that steps up and back land where they began.
    const double exponent = std::round(std::log10(std::max(q.render.minPower, minPowerLowest)));
    q.render.minPower
        = std::clamp(std::pow(10.0, exponent + (direction > 0 ? 1 : -1)), minPowerLowest, minPowerHighest);
    return q;
}

QualitySettings lightSamples(QualitySettings q, int direction)
{
    q.lightSamples = stepCount(q.lightSamples, direction, renderRange::lightSamples);
    return q;
}

QualitySettings samplesPerPixel(QualitySettings q, int direction)
{
    q.render.samplesPerPixel = stepCount(q.render.samplesPerPixel, direction, renderRange::samplesPerPixel);
    return q;
}

QualitySettings resolution(QualitySettings q, int direction)
{
    // Up is more pixels: a smaller divisor.
    q.resolutionDivisor
        = std::clamp(direction > 0 ? q.resolutionDivisor / 2 : q.resolutionDivisor * 2, 1, maxResolutionDivisor);
    return q;
}

} // namespace qualityStep

Image enlargeNearest(const Image &frame, int width, int height)
{
    Image large(width, height);
    for (int y = 0; y < height; ++y) {
        const int sy = std::min(frame.height - 1, y * frame.height / height);
        for (int x = 0; x < width; ++x) {
            const int sx = std::min(frame.width - 1, x * frame.width / width);
            std::copy_n(frame.pixels.begin() + static_cast<std::ptrdiff_t>(frame.index(sx, sy)), 3,
                large.pixels.begin() + static_cast<std::ptrdiff_t>(large.index(x, y)));
        }
    }
    return large;
}

void AccuracyPanel::start(const QualitySettings &referenceSettings, const Camera &camera)
{
    *this = AccuracyPanel();
    m_referenceSettings = referenceSettings;
    m_camera = camera;
}

bool AccuracyPanel::isReferenceFor(const Camera &camera) const
{
    return hasReference() && sameCamera(camera, m_camera);
}

void AccuracyPanel::setReference(const Image &converged, const Camera &camera)
{
    m_reference = converged;
    m_camera = camera;
}

void AccuracyPanel::measureFrame(const QualitySettings &settings, const Image &frame)
{
    m_measured = settings;
    m_psnr.reset();
    if (!hasReference() || frame.empty())
        return;
    const bool sameSize = frame.width == m_reference.width && frame.height == m_reference.height;
    const Image shown = sameSize ? frame : enlargeNearest(frame, m_reference.width, m_reference.height);
    m_psnr = compareImages(shown, m_reference, 0.0).psnr;
}

void AccuracyPanel::measureTime(double frameMs, long long raysPerFrame)
{
    m_frameMs = frameMs;
    m_rays = raysPerFrame;
}

double AccuracyPanel::raysPerSecond() const
{
    return m_frameMs > 0.0 ? static_cast<double>(m_rays) / (m_frameMs / 1000.0) : 0.0;
}

QStringList AccuracyPanel::lines(const QualitySettings &current, int referencePasses, int convergedPasses) const
{
    const RenderSettings &r = current.render;
    QStringList lines;
    lines << tr("accuracy (F2): max depth %1 (+/-), queue %2 (G), min power %3 (M)")
                 .arg(r.maxDepth)
                 .arg(r.queueSize)
                 .arg(r.minPower, 0, 'g', 3);
    lines << tr("light samples %1 (L), %2 spp ([ ]), resolution 1/%3 (U); Shift+key: down")
                 .arg(current.lightSamples)
                 .arg(r.samplesPerPixel)
                 .arg(current.resolutionDivisor);
    lines << tr("frame %1 ms, %2 rays, %3 Mrays/s")
                 .arg(m_frameMs, 0, 'f', 1)
                 .arg(m_rays)
                 .arg(raysPerSecond() / 1e6, 0, 'f', 2);
    if (!hasReference())
        lines << tr("reference: converging at the scene's settings, pass %1/%2")
                     .arg(referencePasses)
                     .arg(convergedPasses);
    else if (!m_psnr)
        lines << tr("PSNR: waiting for a frame");
    else if (std::isinf(*m_psnr))
        lines << tr("PSNR: identical to the reference");
    else
        lines << tr("PSNR %1 dB against the %2-pass reference").arg(*m_psnr, 0, 'f', 1).arg(convergedPasses);
    return lines;
}

} // namespace rt
