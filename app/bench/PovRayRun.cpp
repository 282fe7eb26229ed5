#include "bench/PovRayRun.h"

#include <QFileInfo>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>

#include <cstdlib>

namespace rt {

namespace {

// A render of thousands of objects at 640x480 takes seconds; a minute means it hangs.
constexpr int povRayTimeoutMs = 120000;

std::string lastLines(const QByteArray &output)
{
    constexpr int keep = 600;
    return output.right(keep).toStdString();
}

} // namespace

std::optional<double> parseTraceTimeMs(const std::string &statistics)
{
    static const QRegularExpression traceTime(QStringLiteral("Trace Time:[^(\\n]*\\(\\s*([0-9.]+)\\s+seconds\\)"));
    const QRegularExpressionMatch match = traceTime.match(QString::fromStdString(statistics));
    if (!match.hasMatch())
        return std::nullopt;
    bool ok = false;
    const double seconds = match.captured(1).toDouble(&ok);
    if (!ok)
        return std::nullopt;
    return 1000.0 * seconds;
}

std::string findPovRay()
{
    // findExecutable takes an absolute path as it is where that file is executable.
    const char *program = std::getenv("RAYTRACE_POVRAY");
    return QStandardPaths::findExecutable(
        program && *program ? QString::fromLocal8Bit(program) : QStringLiteral("povray"))
        .toStdString();
}

PovRayResult runPovRay(const std::string &program, const std::string &povFile, const std::string &image, int width,
    int height, int threads)
{
    const QFileInfo pov(QString::fromStdString(povFile));
    QProcess process;
    process.setWorkingDirectory(pov.absolutePath());
    process.setProcessChannelMode(QProcess::MergedChannels);
    process.start(QString::fromStdString(program),
        {QStringLiteral("+W%1").arg(width), QStringLiteral("+H%1").arg(height), QStringLiteral("-D"),
            QStringLiteral("+WT%1").arg(threads), QStringLiteral("+I") + pov.fileName(),
            QStringLiteral("+O") + QFileInfo(QString::fromStdString(image)).absoluteFilePath(),
            QStringLiteral("File_Gamma=1.0")});
    PovRayResult result;
    if (!process.waitForStarted()) {
        result.error = "cannot start " + program + ": " + process.errorString().toStdString();
        return result;
    }
    if (!process.waitForFinished(povRayTimeoutMs)) {
        process.kill();
        process.waitForFinished();
        result.error = program + " did not finish within " + std::to_string(povRayTimeoutMs / 1000) + " s";
        return result;
    }
    const QByteArray output = process.readAll();
    if (process.exitStatus() != QProcess::NormalExit || process.exitCode() != 0) {
        result.error = program + " failed on " + povFile + " (exit " + std::to_string(process.exitCode()) + "): ..."
            + lastLines(output);
        return result;
    }
    const auto ms = parseTraceTimeMs(output.toStdString());
    if (!ms) {
        result.error = program + " printed no \"Trace Time:\" for " + povFile + ": ..." + lastLines(output);
        return result;
    }
    result.ok = true;
    result.traceMs = *ms;
    return result;
}

} // namespace rt
