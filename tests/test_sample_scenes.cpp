// Every sample scene in scenes/, traced by glsl.frag and checked against what does not
// share its code: the CPU reference tracer (double precision), and across backends.
//   GLSL (EGL) vs CPU reference: PSNR >= 38 dB and at most 0.3% of pixels with a
//     channel off by more than 0.1 (edges where float and double disagree on a hit);
//   EGL vs OSMesa: every channel within 1/255;
//   specialised vs full shader (--no-specialize): every channel within 1e-5;
//   no NaN or Inf in any image.
// Images of a failed comparison go to build/test-output/test_sample_scenes/.
#include "context/HeadlessContext.h"
#include "gl/RayRenderer.h"
#include "image/ImageCompare.h"
#include "reference/ReferenceTracer.h"
#include "scene/SceneLoader.h"
#include "support/TestSupport.h"

#include <QtTest>

#include <memory>

using namespace rt;

namespace {

constexpr int width = 160, height = 120;
constexpr double minPsnr = 38.0;
constexpr double edgeThreshold = 0.1, maxEdgeFraction = 0.003;
constexpr double backendTolerance = 1.0 / 255.0;
constexpr double specialisationTolerance = 1e-5;

// A headless context with its renderer; only one is current at a time (GLVND allows one
// current context per thread).
struct TracerBackend {
    std::unique_ptr<HeadlessContext> context;
    std::unique_ptr<RayRenderer> renderer;

    explicit TracerBackend(rt::Backend which)
        : context(createHeadlessContext(which, GlProfile::Core))
        , renderer(std::make_unique<RayRenderer>(context->resolver()))
    {
        context->doneCurrent();
    }
    ~TracerBackend()
    {
        context->makeCurrent();
        renderer.reset();
        context->doneCurrent();
    }
    Image render(const Scene &scene, bool specialize)
    {
        context->makeCurrent();
        renderer->setScene(scene, specialize);
        Image image = renderer->renderImage(width, height);
        context->doneCurrent();
        return image;
    }
};

} // namespace

class SampleScenesTest : public QObject {
    Q_OBJECT
    std::unique_ptr<TracerBackend> m_egl, m_osmesa;

    void checkDifference(const QString &name, const Image &actual, const Image &expected, double psnrAtLeast,
        double threshold, double fractionAtMost)
    {
        const ImageDifference d = compareImages(actual, expected, threshold);
        qInfo("%s: %s", qPrintable(name), d.summary().c_str());
        const bool ok = d.nonFinite == 0 && d.psnr >= psnrAtLeast && d.fractionOver <= fractionAtMost;
        if (!ok) {
            const QString folder = test::saveFailedComparison(name, actual, expected);
            QFAIL(qPrintable(name + QStringLiteral(" differs: ") + QString::fromStdString(d.summary())
                + QStringLiteral("; images in ") + folder));
        }
    }

private slots:
    void initTestCase()
    {
        m_egl = std::make_unique<TracerBackend>(rt::Backend::Egl);
        m_osmesa = std::make_unique<TracerBackend>(rt::Backend::OsMesa);
    }

    void cleanupTestCase()
    {
        m_egl.reset();
        m_osmesa.reset();
    }

    void everySampleSceneMatchesReferenceAndBackends_data()
    {
        QTest::addColumn<QString>("path");
        const QStringList files
            = QDir(test::scenesDir()).entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name);
        QVERIFY2(files.size() >= 8, "scenes/ holds the sample scenes");
        for (const QString &file : files)
            QTest::newRow(qPrintable(file)) << test::scenesDir() + QLatin1Char('/') + file;
    }

    void everySampleSceneMatchesReferenceAndBackends()
    {
        QFETCH(QString, path);
        const QString name = QFileInfo(path).completeBaseName();
        const Scene scene = loadSceneFile(path.toStdString());
        const Image reference = renderReference(scene, width, height, 2);
        const Image egl = m_egl->render(scene, true);
        const Image full = m_egl->render(scene, false);
        const Image osmesa = m_osmesa->render(scene, true);
        QCOMPARE(countNonFinite(reference), 0LL);
        checkDifference(
            name + QStringLiteral("-glsl-vs-reference"), egl, reference, minPsnr, edgeThreshold, maxEdgeFraction);
        checkDifference(name + QStringLiteral("-osmesa-vs-egl"), osmesa, egl, 0.0, backendTolerance, 0.0);
        checkDifference(name + QStringLiteral("-full-vs-specialised"), full, egl, 0.0, specialisationTolerance, 0.0);
    }
};

QTEST_GUILESS_MAIN(SampleScenesTest)
#include "test_sample_scenes.moc"
