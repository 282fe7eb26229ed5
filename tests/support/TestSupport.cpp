#include "support/TestSupport.h"

#include "image/ImageCompare.h"
#include "image/ImageFile.h"

#include <QDir>
#include <QProcess>

#include <glm/geometric.hpp>

namespace rt::test {

QString sourceDir()
{
    return QStringLiteral(RT_SOURCE_DIR);
}
QString scenesDir()
{
    return sourceDir() + QStringLiteral("/scenes");
}
QString testDataDir()
{
    return sourceDir() + QStringLiteral("/tests/data");
}

QString outputDir()
{
    const QString name = qEnvironmentVariable("RT_TEST_NAME", QStringLiteral("test"));
    const QString dir = QStringLiteral(RT_TEST_OUTPUT_DIR) + QLatin1Char('/') + name;
    QDir().mkpath(dir);
    return dir;
}

QString saveFailedComparison(const QString &name, const Image &rendered, const Image &expected)
{
    const QString base = outputDir() + QLatin1Char('/') + name;
    writeImage((base + QStringLiteral("-rendered.exr")).toStdString(), rendered);
    writeImage((base + QStringLiteral("-expected.exr")).toStdString(), expected);
    if (rendered.width == expected.width && rendered.height == expected.height)
        writeImage(
            (base + QStringLiteral("-difference.png")).toStdString(), differenceImage(rendered, expected, 10.0f));
    return outputDir();
}

QString imagesDisagree(const QString &name, const Image &rendered, const Image &expected, double threshold,
    double fractionAtMost, double psnrAtLeast)
{
    const ImageDifference d = compareImages(rendered, expected, threshold);
    qInfo("%s: %s", qPrintable(name), d.summary().c_str());
    if (d.nonFinite == 0 && d.psnr >= psnrAtLeast && d.fractionOver <= fractionAtMost)
        return {};
    const QString folder = saveFailedComparison(name, rendered, expected);
    return name + QStringLiteral(" differs: ") + QString::fromStdString(d.summary()) + QStringLiteral("; images in ")
        + folder;
}

CubeMap paintedSky(int size, const std::function<glm::dvec3(const glm::dvec3 &)> &color)
{
    CubeMap cube;
    for (int f = 0; f < 6; ++f) {
        Image face(size, size);
        for (int r = 0; r < size; ++r)
            for (int c = 0; c < size; ++c) {
                const double sc = 2.0 * (c + 0.5) / size - 1.0, tc = 2.0 * (r + 0.5) / size - 1.0;
                // Table 8.19 solved for the direction, faces +X -X +Y -Y +Z -Z.
                const glm::dvec3 d[6]
                    = {{1, -tc, -sc}, {-1, -tc, sc}, {sc, 1, tc}, {sc, -1, -tc}, {sc, -tc, 1}, {-sc, -tc, -1}};
                face.set(c, r, glm::vec3(color(glm::normalize(d[f]))));
            }
        cube.faces[static_cast<std::size_t>(f)] = face;
    }
    return cube;
}

ProcessResult runProcess(
    const QString &program, const QStringList &arguments, const QProcessEnvironment &environment, int timeoutMs)
{
    QProcess process;
    process.setProcessEnvironment(environment);
    process.start(program, arguments);
    if (!process.waitForFinished(timeoutMs))
        process.kill();
    return {process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1, process.readAllStandardOutput(),
        process.readAllStandardError()};
}

} // namespace rt::test
