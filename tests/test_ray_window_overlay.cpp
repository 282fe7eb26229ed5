// Tests for the RayWindow's info overlay (app/window/RayWindowOverlay.cpp, laid out by
// app/ui/OverlayPainter) as drawn: the lines the painter laid out (its record, written
// by the code that draws) and the pixels of the frame under Xvfb. Every section the
// overlay composes must be on screen, where the layout says, in at most about a third
// of a 640x480 window.
//
// Runs at scale 1 only: the budget is one of a 640x480 window in logical pixels, and
// the pixel checks read the layout's logical rectangles as device pixels. Fails, never
// skips, when X or GL is missing.
#include "scene/BuiltinScene.h"
#include "scene/SceneLoader.h"
#include "support/TestSupport.h"
#include "window/RayWindow.h"

#include <QDir>
#include <QScreen>
#include <QtTest>

#include <functional>
#include <memory>

using namespace rt;

namespace {

const QSize windowSize(640, 480);

// The most of the window the info overlay's default lines may cover: "about a third".
constexpr double coveredFractionLimit = 1.0 / 3.0;

// How long a frame may take to arrive on llvmpipe, first draws (LLVM compiling the
// shader) included; and the 32 passes of a converged 640x480 frame.
constexpr int frameTimeoutMs = 30000;
constexpr int convergeTimeoutMs = 90000;

// A pixel of overlay text: the text is white (or the accuracy panel's yellow) on a
// panel that darkens the frame to a third, so no panel pixel but text gets this bright.
bool isTextPixel(const QColor &c)
{
    return c.lightness() > 150;
}

QString joined(const QStringList &lines)
{
    return lines.join(QLatin1Char('\n'));
}

} // namespace

class RayWindowOverlayTest : public QObject {
    Q_OBJECT
    std::unique_ptr<RayWindow> m_window;

private slots:
    void initTestCase()
    {
        QVERIFY2(QGuiApplication::platformName() == QLatin1String("xcb"),
            "run under Xvfb with QT_QPA_PLATFORM=xcb (ctest does)");
        QCOMPARE(QGuiApplication::primaryScreen()->devicePixelRatio(), 1.0);
    }

    void cleanup() { m_window.reset(); }

    void everySectionComposedIsDrawn()
    {
        // In each state the overlay's lines, as the painter laid them out, are exactly
        // the lines infoPanels() composes; and the lines of the heatmap, the effect
        // toggles and the split are among them.
        openWindow(loadBuiltinScene(), QString());
        const struct {
            const char *state;
            std::function<void()> enter;
            QString mustShow;
        } states[] = {
            {"default", [] {}, QStringLiteral("F1 help")},
            {"heatmap", [this] { m_window->setFrameView(FrameView::Heatmap); }, QStringLiteral("rays this frame: ")},
            {"shadows off", [this] { QTest::keyClick(m_window.get(), Qt::Key_F7); }, QStringLiteral("effects off: ")},
            {"split", [this] { m_window->setSplit(0.5); },
                QStringLiteral("a mirror or glass ball (phong_factor 0) has no local term there and is black")},
            {"accuracy panel", [this] { QTest::keyClick(m_window.get(), Qt::Key_F2); },
                QStringLiteral("accuracy (F2): ")},
        };
        for (const auto &state : states) {
            state.enter();
            convergeAndRepaint();
            // The top panels: a message (the view just chosen) may still show at the bottom.
            const QStringList drawn = m_window->drawnOverlay().topSourceLines();
            qInfo("%s: %d lines drawn:\n%s", state.state, static_cast<int>(drawn.size()), qPrintable(joined(drawn)));
            const QStringList composed = m_window->infoLines();
            if (drawn != composed)
                qWarning("%s: composed but not drawn as composed:\n%s", state.state, qPrintable(joined(composed)));
            QVERIFY2(drawn == composed, state.state);
            QVERIFY2(joined(drawn).contains(state.mustShow), state.state);
        }
    }

    void theInfoOverlayCoversAtMostAThirdOfTheWindow()
    {
        // The built-in scene and every sample scene, with the default lines (no view,
        // no split, no accuracy panel), at 640x480.
        struct Case {
            QString name;
            Scene scene;
            QString path;
        };
        std::vector<Case> cases {{QStringLiteral("built-in scene"), loadBuiltinScene(), QString()}};
        const QDir scenes(test::scenesDir());
        for (const QString &file : scenes.entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name))
            cases.push_back({file, loadSceneFile(scenes.filePath(file).toStdString()), scenes.filePath(file)});
        QVERIFY(cases.size() > 5);
        for (const Case &c : cases) {
            openWindow(c.scene, c.path);
            const OverlayLayout &layout = m_window->drawnOverlay();
            const double fraction
                = static_cast<double>(layout.coveredArea()) / (windowSize.width() * windowSize.height());
            QStringList panels;
            for (const QRect &panel : layout.panels)
                panels << QStringLiteral("%1x%2").arg(panel.width()).arg(panel.height());
            qInfo("%-24s panels %s, %d lines: %.1f %% of the window", qPrintable(c.name),
                qPrintable(panels.join(QLatin1Char(' '))), static_cast<int>(layout.lines.size()), 100.0 * fraction);
            QVERIFY2(fraction <= coveredFractionLimit, qPrintable(c.name));
            m_window.reset();
        }
    }

    void aLongDescriptionIsCutToThreeLines()
    {
        Scene scene = loadBuiltinScene();
        const QString description = QStringLiteral("A ball of glass on a floor, under a sky. ").repeated(20);
        scene.description = description.toStdString();
        openWindow(scene, QString());
        QStringList pieces;
        for (const LaidOutLine &line : m_window->drawnOverlay().lines)
            if (line.source == description)
                pieces << line.text;
        qInfo("the description as drawn:\n%s", qPrintable(joined(pieces)));
        QCOMPARE(pieces.size(), 3);
        QVERIFY(pieces.last().endsWith(QChar(0x2026)));
    }

    void keyIFoldsTheOverlayAwayAndBack()
    {
        openWindow(loadBuiltinScene(), QString());
        QVERIFY(!m_window->drawnOverlay().panels.isEmpty());
        QTest::keyClick(m_window.get(), Qt::Key_I);
        convergeAndRepaint();
        QVERIFY(!m_window->isOverlayVisible());
        QCOMPARE(m_window->drawnOverlay().panels.size(), 0);
        QTest::keyClick(m_window.get(), Qt::Key_I);
        convergeAndRepaint();
        QVERIFY(m_window->isOverlayVisible());
        QCOMPARE(m_window->drawnOverlay().topSourceLines(), m_window->infoLines());
    }

    void textIsDrawnWhereTheLayoutSaysIt()
    {
        // The converged frame with the overlay and without: every laid-out line has
        // text pixels inside its rectangle, and no text pixel lies in a panel outside
        // the rectangles (one pixel of slack for glyphs that overhang their advance).
        openWindow(loadBuiltinScene(), QString());
        m_window->setFrameView(FrameView::Heatmap);
        m_window->setSplit(0.5);
        convergeAndRepaint();
        const QImage info = m_window->grabFramebuffer();
        const OverlayLayout layout = m_window->drawnOverlay();
        QVERIFY(info.save(test::outputDir() + QStringLiteral("/overlay_heatmap_split.png")));
        m_window->setOverlayVisible(false);
        repaint();
        const QImage plain = m_window->grabFramebuffer();
        QCOMPARE(info.size(), plain.size());
        QVERIFY(!layout.lines.isEmpty());
        const auto textPixels = [&](const QRect &rect) {
            int count = 0;
            for (int y = rect.top(); y <= rect.bottom(); ++y)
                for (int x = rect.left(); x <= rect.right(); ++x)
                    count += isTextPixel(info.pixelColor(x, y));
            return count;
        };
        for (const LaidOutLine &line : layout.lines) {
            const int count = textPixels(line.rect);
            if (count < line.text.trimmed().size())
                qWarning("line \"%s\" at %d,%d %dx%d: %d text pixels", qPrintable(line.text), line.rect.x(),
                    line.rect.y(), line.rect.width(), line.rect.height(), count);
            QVERIFY2(count >= line.text.trimmed().size(), qPrintable(line.text));
            // A message at the bottom shows with the info overlay folded too.
            QVERIFY2(line.bottom || info.copy(line.rect) != plain.copy(line.rect), qPrintable(line.text));
        }
        int stray = 0;
        for (const QRect &panel : layout.panels)
            for (int y = panel.top(); y <= panel.bottom(); ++y)
                for (int x = panel.left(); x <= panel.right(); ++x) {
                    bool inLine = false;
                    for (const LaidOutLine &line : layout.lines)
                        inLine = inLine || line.rect.adjusted(-1, -1, 1, 1).contains(x, y);
                    stray += !inLine && isTextPixel(info.pixelColor(x, y));
                }
        qInfo("%d lines in %d panels; %d text pixels outside the lines' rectangles",
            static_cast<int>(layout.lines.size()), static_cast<int>(layout.panels.size()), stray);
        QCOMPARE(stray, 0);
    }

private:
    void openWindow(const Scene &scene, const QString &path)
    {
        m_window = std::make_unique<RayWindow>(scene, path);
        m_window->resize(windowSize);
        m_window->setPosition(20, 20);
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
        QTRY_VERIFY_WITH_TIMEOUT(m_window->framesPainted() > 0, frameTimeoutMs);
        QVERIFY2(m_window->errorText().isEmpty(), qPrintable(m_window->errorText()));
        QCOMPARE(m_window->size(), windowSize);
    }

    // One more paint, of a converged frame: nothing in the overlay changes after it.
    void convergeAndRepaint()
    {
        QTRY_VERIFY_WITH_TIMEOUT(m_window->isConverged(), convergeTimeoutMs);
        repaint();
    }

    void repaint()
    {
        const int frames = m_window->framesPainted();
        m_window->update();
        QTRY_VERIFY_WITH_TIMEOUT(m_window->framesPainted() > frames, frameTimeoutMs);
    }
};

QTEST_MAIN(RayWindowOverlayTest)
#include "test_ray_window_overlay.moc"
