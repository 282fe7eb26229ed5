// One scene, both tracers, one verdict: the GLSL tracer (rt::RayRenderer on EGL, single
// precision, the specialised program a user gets) against the CPU reference
// (rt::renderReference, double precision), at a small size.
//
// The tolerance (docs/differential-testing.md): a pixel disagrees when a channel differs
// by more than 0.1 from the reference. Off every discontinuity float and double differ by
// ~1e-6 of the value, so such a pixel is either a bug or a pixel whose ray passes within
// float rounding of a discontinuity (an edge, a shadow's edge, the critical angle), where
// either answer is right. Those are told apart by asking the reference itself: it renders
// the scene again with the camera moved and turned by a hair (1e-5 of the viewing
// distance, some 170 float ulps: far above the shader's rounding, far below anything a
// picture shows), and with every sphere's radius scaled by 1 -+ 2^-22 and by a half and a
// quarter of that (what rounding a huge sphere to float moves its surface by, at three
// steps since a pixel need not change monotonically); a pixel within 0.1 of the range those
// renders span is explained. A scene agrees when every disagreeing pixel is explained.
#pragma once

#include "image/Image.h"
#include "image/ImageCompare.h"
#include "scene/Scene.h"

#include <QJsonObject>
#include <QString>

#include <memory>

namespace rt {
class HeadlessContext;
class RayRenderer;
} // namespace rt

namespace rt::differential {

struct Tolerance {
    double channel = 0.1; // a pixel disagrees when some channel differs by more
    double cameraShift = 1e-5; // the hair the camera moves and turns by, relative to the viewing distance
    // Spheres are grown and shrunk by this share (4 half-ulps of a float), by a half and by a quarter of it.
    double radiusScale = 0x1p-22;
};

struct Verdict {
    bool agrees = false;
    ImageDifference difference; // GLSL against the reference, at Tolerance::channel
    long long pixelsOver = 0; // pixels with a channel off by more than Tolerance::channel
    long long unexplained = 0; // ... outside the range of the perturbed references
    Image glsl, reference;
    QString summary() const;
};

class DifferentialRunner {
public:
    // assetsDir: the folder relative names in the scenes are resolved from.
    explicit DifferentialRunner(QString assetsDir, Tolerance tolerance = {});
    ~DifferentialRunner();
    DifferentialRunner(const DifferentialRunner &) = delete;
    DifferentialRunner &operator=(const DifferentialRunner &) = delete;

    // Through the project's loader (throws rt::SceneError for a refused scene).
    Scene load(const QJsonObject &json, const QString &name) const;
    Verdict compare(const Scene &scene, int width, int height);
    // Loads and compares; a scene the loader refuses throws.
    Verdict compare(const QJsonObject &json, int width, int height);

    // Programs compiled so far (each a new feature set: 1-2 s of llvmpipe's time).
    std::size_t programsCompiled() const;

private:
    QString m_assetsDir;
    Tolerance m_tolerance;
    std::unique_ptr<HeadlessContext> m_context;
    std::unique_ptr<RayRenderer> m_renderer;
    std::size_t m_retiredPrograms = 0; // compiled by renderers replaced since
};

// Writes DIR/scene.json (with its size in "extra"), glsl.exr, reference.exr and
// difference.png (x10) for a person to look at.
void writeFinding(const QString &dir, const QJsonObject &scene, int width, int height, const Verdict &verdict);

// The size a regression scene is replayed at: extra.differential.{width, height}.
QJsonObject withSize(QJsonObject scene, int width, int height);
bool sizeOf(const QJsonObject &scene, int &width, int &height);

} // namespace rt::differential
