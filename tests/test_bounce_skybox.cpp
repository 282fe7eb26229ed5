// Tests for bounce_demo/SkyBox: the six face quads show, in every direction, the texel
// that OpenGL's cube-map rule (OpenGL 4.6 table 8.19, the project's skybox convention)
// selects. The expected pictures come from the CPU reference tracer's skybox lookup.
#include "FixedFunctionGl.h"
#include "HeadlessRender.h"
#include "SkyBox.h"
#include "support/TestSupport.h"

#include "context/HeadlessContext.h"
#include "image/ImageFile.h"
#include "reference/SkyboxLookup.h"
#include "skybox/SkyboxLoader.h"

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>

#include <QDir>
#include <QtTest>

#include <algorithm>
#include <array>
#include <memory>

using namespace rt;
using namespace rt::bounce;

namespace {

constexpr int viewSize = 96;
constexpr int faceSize = 64;

struct View {
    const char *name;
    glm::dvec3 forward;
    glm::dvec3 up;
    int face; // the face straight ahead, in CubeMap order +X -X +Y -Y +Z -Z
};

const std::array<View, 6> views
    = {{{"+X", {1, 0, 0}, {0, 1, 0}, 0}, {"-X", {-1, 0, 0}, {0, 1, 0}, 1}, {"+Y", {0, 1, 0}, {0, 0, 1}, 2},
        {"-Y", {0, -1, 0}, {0, 0, -1}, 3}, {"+Z", {0, 0, 1}, {0, 1, 0}, 4}, {"-Z", {0, 0, -1}, {0, 1, 0}, 5}}};

glm::dmat4 viewProjection(const View &view)
{
    return glm::perspective(glm::radians(90.0), 1.0, 0.1, 10.0) * glm::lookAt(glm::dvec3(0.0), view.forward, view.up);
}

// What the view should show: the CPU reference tracer's skybox lookup (table 8.19,
// bilinear within a face) of each pixel's direction, so the demo's sky is the tracer's.
Image expectedView(const CubeMap &cube, const View &view)
{
    const glm::dmat4 inverse = glm::inverse(viewProjection(view));
    Image image(viewSize, viewSize);
    for (int y = 0; y < viewSize; ++y) {
        for (int x = 0; x < viewSize; ++x) {
            const glm::dvec4 p
                = inverse * glm::dvec4(2.0 * (x + 0.5) / viewSize - 1.0, 1.0 - 2.0 * (y + 0.5) / viewSize, 1.0, 1.0);
            image.set(x, y, glm::vec3(reference::skyboxLookup(cube, glm::dvec3(p) / p.w)));
        }
    }
    return image;
}

// Six faces of distinct colours, each with a white square in its image's top-left
// quadrant, so a face shown mirrored or turned puts the square elsewhere.
void writeOrientationFaces(const std::string &folder)
{
    const std::array<glm::vec3, 6> colours = {{{0.8f, 0.1f, 0.1f}, {0.1f, 0.7f, 0.7f}, {0.6f, 0.9f, 0.6f},
        {0.4f, 0.1f, 0.4f}, {0.1f, 0.2f, 0.8f}, {0.9f, 0.8f, 0.1f}}};
    for (std::size_t f = 0; f < 6; ++f) {
        Image face(faceSize, faceSize);
        for (int y = 0; y < faceSize; ++y) {
            for (int x = 0; x < faceSize; ++x) {
                const bool marker = x >= 6 && x < 22 && y >= 6 && y < 22;
                face.set(x, y, marker ? glm::vec3(1.0f) : colours[f]);
            }
        }
        writeImage(folder + "/" + cubeMapFaceNames[f] + ".png", face);
    }
}

} // namespace

class SkyBoxTest : public QObject {
    Q_OBJECT

    std::unique_ptr<HeadlessContext> m_context;
    std::unique_ptr<FixedFunctionGl> m_gl;

    Image renderView(const SkyBox &sky, const View &view)
    {
        const FixedFunctionGl &gl = *m_gl;
        return renderOffscreen(gl, viewSize, viewSize, [&] {
            gl.glViewport(0, 0, viewSize, viewSize);
            gl.glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
            gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            const glm::mat4 projection = glm::perspective(glm::radians(90.0f), 1.0f, 0.1f, 10.0f);
            const glm::mat4 camera = glm::lookAt(glm::vec3(0.0f), glm::vec3(view.forward), glm::vec3(view.up));
            gl.glMatrixMode(GL_PROJECTION);
            gl.glLoadMatrixf(glm::value_ptr(projection));
            gl.glMatrixMode(GL_MODELVIEW);
            gl.glLoadMatrixf(glm::value_ptr(camera));
            sky.draw();
        });
    }

    // Every view compared with the CPU's lookup; returns the worst share of pixels off
    // by more than `tolerance`.
    void compareAllViews(const std::string &folder, const QString &label, double tolerance, double allowedShare)
    {
        const CubeMap cube = loadCubeMap(folder, 4096);
        SkyBox sky;
        sky.init(*m_gl, folder);
        for (const View &view : views) {
            const Image rendered = renderView(sky, view);
            const Image expected = expectedView(cube, view);
            long long off = 0;
            double sumError = 0.0, sumLuminance = 0.0;
            for (int y = 0; y < viewSize; ++y) {
                for (int x = 0; x < viewSize; ++x) {
                    const glm::dvec3 d = glm::abs(glm::dvec3(rendered.at(x, y)) - glm::dvec3(expected.at(x, y)));
                    off += std::max({d.r, d.g, d.b}) > tolerance;
                    sumError += (d.r + d.g + d.b) / 3.0;
                    const glm::vec3 c = rendered.at(x, y);
                    sumLuminance += 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
                }
            }
            const double n = double(viewSize) * viewSize;
            const double share = off / n;
            qInfo("%s looking %s: %.2f%% of pixels off by > %.2f, mean |error| %.4f, mean luminance %.3f",
                qPrintable(label), view.name, 100.0 * share, tolerance, sumError / n, sumLuminance / n);
            if (share > allowedShare) {
                const QString name = label + QStringLiteral("-") + QString::fromLatin1(view.name);
                QFAIL(qPrintable(QStringLiteral("%1 differs from the cube-map rule; images in %2")
                                     .arg(name, rt::test::saveFailedComparison(name, rendered, expected))));
            }
            QVERIFY2(sumLuminance / n > 0.02, "the sky is black");
        }
        sky.release();
    }

private slots:
    void initTestCase()
    {
        m_context = createHeadlessContext(Backend::Egl, GlProfile::Compatibility);
        m_gl = std::make_unique<FixedFunctionGl>(m_context->resolver());
    }
    void cleanupTestCase()
    {
        m_gl.reset();
        m_context.reset();
    }

    void facesKeepTheDocumentsOrder()
    {
        // front, back, left, right, top, bottom for a camera looking along -Z.
        const std::array<int, 6> expected = {5, 4, 1, 0, 2, 3};
        QVERIFY(skyBoxFaceOrder == expected);
    }

    void lookingAlongAnAxisShowsThatFace()
    {
        const QString folder = rt::test::outputDir() + QStringLiteral("/orientation-faces");
        QDir().mkpath(folder);
        writeOrientationFaces(folder.toStdString());
        const CubeMap cube = loadCubeMap(folder.toStdString(), 4096);
        SkyBox sky;
        sky.init(*m_gl, folder.toStdString());
        for (const View &view : views) {
            const Image rendered = renderView(sky, view);
            // Straight ahead: the face's own colour (its centre is off the marker).
            const glm::vec3 ahead = rendered.at(viewSize / 2, viewSize / 2);
            const glm::vec3 faceCentre = cube.faces[std::size_t(view.face)].at(faceSize / 2, faceSize / 2);
            QVERIFY2(glm::length(ahead - faceCentre) < 0.01f, view.name);
        }
        sky.release();
    }

    void everyDirectionShowsTheCubeMapTexel()
    {
        // Sharp-edged markers: only pixels on a marker's edge may differ.
        const QString folder = rt::test::outputDir() + QStringLiteral("/orientation-faces");
        QDir().mkpath(folder);
        writeOrientationFaces(folder.toStdString());
        compareAllViews(folder.toStdString(), QStringLiteral("orientation-faces"), 0.05, 0.02);
    }

    void bundledSkyboxesAreOrientedAndNotBlack_data()
    {
        QTest::addColumn<QString>("name");
        for (const char *name : {"lake", "sunset", "orientation"})
            QTest::newRow(name) << QString::fromLatin1(name);
    }
    void bundledSkyboxesAreOrientedAndNotBlack()
    {
        QFETCH(QString, name);
        const auto folder = findSkyboxFolder(name.toStdString(), bundledSkyboxRoot());
        QVERIFY2(folder,
            qPrintable(
                QStringLiteral("no bundled skybox %1 in %2").arg(name, QString::fromStdString(bundledSkyboxRoot()))));
        compareAllViews(*folder, name, 0.05, 0.03);
    }

    void missingFaceIsReportedByName()
    {
        const QString folder = rt::test::outputDir() + QStringLiteral("/five-faces");
        QDir().mkpath(folder);
        writeOrientationFaces(folder.toStdString());
        QFile::remove(folder + QStringLiteral("/ny.png"));
        SkyBox sky;
        try {
            sky.init(*m_gl, folder.toStdString());
            QFAIL("no exception");
        } catch (const ImageError &e) {
            QVERIFY(QString::fromUtf8(e.what()).contains(QStringLiteral("ny")));
        }
        QVERIFY(!sky.loaded());
    }
};

QTEST_GUILESS_MAIN(SkyBoxTest)
#include "test_bounce_skybox.moc"
