// What every test of the project shares: where the sample scenes and test data are,
// and how a failed image comparison is saved for a person to look at.
#pragma once

#include "image/Image.h"
#include "skybox/CubeMap.h"

#include <glm/vec3.hpp>

#include <QByteArray>
#include <QProcessEnvironment>
#include <QString>
#include <QStringList>

#include <functional>
#include <limits>

namespace rt::test {

// The project's source folder, scenes/ and tests/data/.
QString sourceDir();
QString scenesDir();
QString testDataDir();

// build/test-output/<test name>/, created on first use.
QString outputDir();

// Writes <name>-rendered.exr, <name>-expected.exr and <name>-difference.png (x10)
// into outputDir() and returns the folder, for the failure message.
QString saveFailedComparison(const QString &name, const Image &rendered, const Image &expected);

// Compares rendered with expected (compareImages at threshold) and prints the summary.
// Empty when they agree: no non-finite channel, PSNR at least psnrAtLeast, at most
// fractionAtMost of the pixels over threshold; else the images are saved and the
// failure message names the difference and the folder.
QString imagesDisagree(const QString &name, const Image &rendered, const Image &expected, double threshold,
    double fractionAtMost, double psnrAtLeast = -std::numeric_limits<double>::infinity());

// A cube map painted by a function of the direction of each texel's centre (OpenGL table
// 8.19 solved for the direction, as the scene format tells a generator to paint one), so
// the sky has whatever symmetry or smoothness the function has.
CubeMap paintedSky(int size, const std::function<glm::dvec3(const glm::dvec3 &)> &color);

// A program run to its end: its exit code (-1 where it crashed or was killed at the
// timeout) and what it printed.
struct ProcessResult {
    int exitCode = -1;
    QByteArray out, err;
};
ProcessResult runProcess(
    const QString &program, const QStringList &arguments, const QProcessEnvironment &environment, int timeoutMs);

} // namespace rt::test
