// differential_tester: random scenes through both tracers, for hunts longer than CI's.
//
//   differential_tester --seeds 0..999 [--size 32x24] [--out DIR] [--scenes-per-structure K]
//   differential_tester --minutes 30 [--size ...] [--out DIR]      fresh seeds from the clock
//   differential_tester --scene FILE [--size WxH] [--out DIR]       one scene file, not shrunk
//
// Each scene of the range is generated (SceneGenerator), loaded by the project's loader,
// traced by glsl.frag and by the CPU reference and compared (DifferentialRun). A
// disagreement is shrunk (SceneShrinker) and written to DIR/seed-N/: the minimal scene
// (with its size), both images and their difference. Exit status 0 when every scene
// agrees, 1 when some did not, 2 for bad arguments. docs/differential-testing.md.
#include "differential/DifferentialRun.h"
#include "differential/SceneGenerator.h"
#include "differential/SceneShrinker.h"
#include "scene/SceneLoader.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDateTime>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QRegularExpression>

#include <glm/common.hpp>

#include <algorithm>
#include <cstdio>

using namespace rt;
using namespace rt::differential;

namespace {

bool parsePair(const QString &text, const QString &separator, qulonglong &a, qulonglong &b)
{
    const QStringList parts = text.split(separator);
    bool okA = false, okB = false;
    if (parts.size() == 2) {
        a = parts[0].toULongLong(&okA);
        b = parts[1].toULongLong(&okB);
    }
    return okA && okB && a <= b;
}

// The compare mode: one scene file (a finding, open or kept) at its recorded size or --size,
// its verdict and every pixel over the channel tolerance with both tracers' values, and the
// images written to DIR/NAME/ for a person to look at.
int compareSceneFile(DifferentialRunner &runner, const QString &path, int width, int height, const QString &out)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        std::fprintf(stderr, "differential_tester: cannot read %s\n", qPrintable(path));
        return 2;
    }
    const QJsonObject json = QJsonDocument::fromJson(file.readAll()).object();
    if (width == 0 && !sizeOf(json, width, height)) {
        width = 32;
        height = 24;
    }
    try {
        const Scene scene = loadSceneFile(path.toStdString());
        const Verdict verdict = runner.compare(scene, width, height);
        std::printf("%s at %dx%d: %s\n", qPrintable(path), width, height, qPrintable(verdict.summary()));
        const double tolerance = Tolerance {}.channel;
        for (int y = 0; y < height; ++y) {
            for (int x = 0; x < width; ++x) {
                const glm::vec3 g = verdict.glsl.at(x, y), r = verdict.reference.at(x, y);
                const glm::vec3 d = glm::abs(g - r);
                if (!(std::max({d.x, d.y, d.z}) <= tolerance))
                    std::printf("  pixel (%d, %d): glsl (%.4f %.4f %.4f), reference (%.4f %.4f %.4f)\n", x, y,
                        double(g.x), double(g.y), double(g.z), double(r.x), double(r.y), double(r.z));
            }
        }
        const QString dir = out + QLatin1Char('/') + QFileInfo(path).completeBaseName();
        writeFinding(dir, json, width, height, verdict);
        std::printf("  written to %s\n", qPrintable(dir));
        return verdict.agrees ? 0 : 1;
    } catch (const SceneError &error) {
        std::fprintf(stderr, "%s\n", error.what());
        return 2;
    }
}

} // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    QCommandLineParser parser;
    parser.setApplicationDescription("Random scenes through glsl.frag and the CPU reference; shrinks disagreements.");
    parser.addHelpOption();
    parser.addOption({"seeds", "Seeds A..B (inclusive).", "A..B"});
    parser.addOption({"minutes", "Run for N minutes on fresh seeds.", "N"});
    parser.addOption({"scene", "Compare one scene file (at its extra.differential size unless --size).", "FILE"});
    parser.addOption({"size", "Image size (default 32x24).", "WxH", "32x24"});
    parser.addOption({"out", "Folder for findings (default differential-findings).", "DIR", "differential-findings"});
    parser.addOption({"scenes-per-structure", "Scenes sharing one structure (default 1).", "K", "1"});
    parser.addOption({"assets", "Folder the scenes' names resolve from.", "DIR", RT_DIFFERENTIAL_ASSETS});
    parser.process(app);

    qulonglong first = 0, last = 0, width = 0, height = 0;
    if (parser.isSet("scene")) {
        const QRegularExpressionMatch size = QRegularExpression("^([0-9]+)x([0-9]+)$").match(parser.value("size"));
        const bool sized = parser.isSet("size") && size.hasMatch();
        DifferentialRunner runner(parser.value("assets"));
        return compareSceneFile(runner, parser.value("scene"), sized ? size.captured(1).toInt() : 0,
            sized ? size.captured(2).toInt() : 0, parser.value("out"));
    }
    const bool bySeeds = parser.isSet("seeds");
    double minutes = 0.0;
    if (bySeeds == parser.isSet("minutes")) {
        std::fprintf(stderr, "differential_tester: give exactly one of --seeds A..B and --minutes N\n");
        return 2;
    }
    if (bySeeds && !parsePair(parser.value("seeds"), QStringLiteral(".."), first, last)) {
        std::fprintf(stderr, "differential_tester: --seeds wants A..B with A <= B\n");
        return 2;
    }
    if (!bySeeds) {
        bool ok = false;
        minutes = parser.value("minutes").toDouble(&ok);
        if (!ok || minutes <= 0) {
            std::fprintf(stderr, "differential_tester: --minutes wants a positive number\n");
            return 2;
        }
        // Fresh seeds: from the clock, printed so that a run can be repeated.
        first = static_cast<qulonglong>(QDateTime::currentMSecsSinceEpoch()) * 1000u;
        last = ~0ull;
    }
    const QRegularExpressionMatch size = QRegularExpression("^([0-9]+)x([0-9]+)$").match(parser.value("size"));
    width = size.captured(1).toULongLong();
    height = size.captured(2).toULongLong();
    if (!size.hasMatch() || width == 0 || height == 0 || width > 4096 || height > 4096) {
        std::fprintf(stderr, "differential_tester: --size wants WxH\n");
        return 2;
    }
    GeneratorOptions options;
    options.scenesPerStructure = parser.value("scenes-per-structure").toInt();
    const QString out = parser.value("out");

    DifferentialRunner runner(parser.value("assets"));
    QElapsedTimer clock;
    clock.start();
    long long scenes = 0, findings = 0;
    std::printf(
        "seeds from %llu, %llux%llu, %d scenes per structure\n", first, width, height, options.scenesPerStructure);
    for (qulonglong seed = first; seed <= last; ++seed) {
        if (!bySeeds && clock.elapsed() > minutes * 60000.0)
            break;
        const QJsonObject scene = generateScene(seed, options);
        const Verdict verdict = runner.compare(scene, int(width), int(height));
        ++scenes;
        if (!verdict.agrees) {
            ++findings;
            std::printf("seed %llu: %s\n", seed, qPrintable(verdict.summary()));
            std::fflush(stdout);
            const ShrinkCase minimal = shrinkScene({scene, int(width), int(height)}, [&runner](const ShrinkCase &c) {
                try {
                    return !runner.compare(c.scene, c.width, c.height).agrees;
                } catch (const SceneError &) {
                    return false; // the candidate is not a valid scene
                }
            });
            const Verdict last = runner.compare(minimal.scene, minimal.width, minimal.height);
            const QString dir = QStringLiteral("%1/seed-%2").arg(out).arg(seed);
            writeFinding(dir, minimal.scene, minimal.width, minimal.height, last);
            std::printf("  shrunk to %dx%d: %s\n  written to %s\n", minimal.width, minimal.height,
                qPrintable(last.summary()), qPrintable(dir));
        }
        if (scenes % 100 == 0)
            std::printf("%lld scenes, %lld findings, %.0f s, %zu programs\n", scenes, findings,
                clock.elapsed() / 1000.0, runner.programsCompiled());
        std::fflush(stdout);
        if (seed == last)
            break;
    }
    std::printf("done: %lld scenes, %lld findings, %.1f s\n", scenes, findings, clock.elapsed() / 1000.0);
    return findings == 0 ? 0 : 1;
}
