// The effect toggles (scene/Effects.h, shader/EffectMask): each effect switched off is
// compiled out of glsl.frag, and the image is the CPU reference's with that effect off,
// within test_sample_scenes' tolerance (PSNR >= 38 dB, at most 0.3% of pixels with a
// channel off by more than 0.1); the heatmap's counts then agree exactly as with every
// effect on (at most 0.5% of pixels differ, test_frame_views).
#include "context/HeadlessContext.h"
#include "gl/RayRenderer.h"
#include "image/ImageCompare.h"
#include "reference/ReferenceTracer.h"
#include "scene/SceneLoader.h"
#include "shader/EffectMask.h"
#include "support/TestSupport.h"

#include <QtTest>

#include <algorithm>
#include <memory>

using namespace rt;

namespace {

constexpr int width = 96, height = 72;
constexpr double minPsnr = 38.0, edgeThreshold = 0.1, maxEdgeFraction = 0.003;
constexpr double maxCountMismatch = 0.005;

Scene sampleScene(const QString &name)
{
    return loadSceneFile((test::scenesDir() + QLatin1Char('/') + name).toStdString());
}

bool compiledIn(const ShaderFeatures &features, const std::string &name)
{
    const std::vector<std::string> names = features.names();
    return std::find(names.begin(), names.end(), name) != names.end();
}

} // namespace

class EffectTogglesTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;
    std::unique_ptr<RayRenderer> m_renderer;

    void check(const QString &name, const Image &glsl, const Image &reference, double psnrAtLeast, double threshold,
        double fractionAtMost)
    {
        const QString why = test::imagesDisagree(name, glsl, reference, threshold, fractionAtMost, psnrAtLeast);
        QVERIFY2(why.isEmpty(), qPrintable(why));
    }

private slots:
    void initTestCase()
    {
        m_context = createHeadlessContext(Backend::Egl, GlProfile::Core);
        m_renderer = std::make_unique<RayRenderer>(m_context->resolver());
    }

    void cleanupTestCase()
    {
        m_renderer.reset();
        m_context.reset();
    }

    void effectOffMatchesReferenceWithoutIt_data()
    {
        QTest::addColumn<QString>("scene");
        QTest::addColumn<QString>("effect");
        // default: glass, a mirror, a box, a textured floor; soft_shadows: a disc light (and
        // no mirror or glass: its light's two effects only).
        for (const std::string &effect : effectNames())
            QTest::newRow(qPrintable(QStringLiteral("default ") + QString::fromStdString(effect)))
                << QStringLiteral("default.json") << QString::fromStdString(effect);
        for (const char *effect : {"shadows", "local"})
            QTest::newRow(qPrintable(QStringLiteral("soft_shadows ") + QLatin1String(effect)))
                << QStringLiteral("soft_shadows.json") << QString::fromLatin1(effect);
    }

    void effectOffMatchesReferenceWithoutIt()
    {
        QFETCH(QString, scene);
        QFETCH(QString, effect);
        const Scene loaded = sampleScene(scene);
        Effects effects;
        QVERIFY(switchEffectOff(effects, effect.toStdString()));

        m_renderer->setScene(loaded);
        m_renderer->setEffects(effects);
        const Image glsl = m_renderer->renderImage(width, height);
        m_renderer->setView(FrameView::Heatmap);
        const Image counts = m_renderer->renderImage(width, height);
        const ShaderFeatures compiled = m_renderer->features();
        m_renderer->setView(FrameView::Shaded);
        m_renderer->setEffects({});

        const QString name = QFileInfo(scene).completeBaseName() + QLatin1Char('-') + effect + QStringLiteral("-off");
        check(name, glsl, renderReferenceView(loaded, FrameView::Shaded, width, height, 2, effects), minPsnr,
            edgeThreshold, maxEdgeFraction);
        check(name + QStringLiteral("-heatmap"), counts,
            renderReferenceView(loaded, FrameView::Heatmap, width, height, 2, effects), 0.0, 0.5, maxCountMismatch);
        // Compiled out, not branched around: the effect's define is gone.
        const std::string define = effect == QLatin1String("local") ? "local_shading" : effect.toStdString();
        QVERIFY(!compiledIn(compiled, define));
    }

    void switchingAnEffectOffChangesThePicture()
    {
        // Each effect matters in the default scene: off, the image is not the full one.
        const Scene scene = sampleScene(QStringLiteral("default.json"));
        m_renderer->setScene(scene);
        const Image full = m_renderer->renderImage(width, height);
        for (const std::string &effect : effectNames()) {
            Effects effects;
            switchEffectOff(effects, effect);
            m_renderer->setEffects(effects);
            const ImageDifference d = compareImages(m_renderer->renderImage(width, height), full, 0.05);
            qInfo("%s off: %s", effect.c_str(), d.summary().c_str());
            QVERIFY2(d.fractionOver > 0.005, effect.c_str());
        }
        m_renderer->setEffects({});
        QCOMPARE(compareImages(m_renderer->renderImage(width, height), full, 0.0).maxAbs, 0.0);
    }

    void maskFollowsTheEffectsRules()
    {
        const ShaderFeatures all = featuresFor(sampleScene(QStringLiteral("default.json")));
        QVERIFY(all.transport && all.refraction && all.local && all.shadows);
        Effects noReflection;
        noReflection.reflection = false;
        const ShaderFeatures a = withEffects(all, noReflection);
        QVERIFY(!a.transport && !a.refraction && a.local && a.shadows);
        QCOMPARE(a.queueSize, 1);
        Effects noLocal;
        noLocal.local = false;
        const ShaderFeatures b = withEffects(all, noLocal);
        QVERIFY(!b.local && !b.shadows && !b.softShadows && b.transport && b.refraction);
        QCOMPARE(withEffects(all, {}), all);
    }
};

QTEST_GUILESS_MAIN(EffectTogglesTest)
#include "test_effect_toggles.moc"
