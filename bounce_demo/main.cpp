// bounce_demo: the bouncing ball of the design document §2-§3, in a window or headless.
//
//   bounce_demo [--material K] [--light-angle A] [--skybox NAME]
//   bounce_demo --render OUT [--size WxH] [--time T] [--material K] [--light-angle A]
//               [--skybox NAME] [--backend egl|osmesa]
//
// Exit status: 0 ok, 2 bad arguments (one message on stderr), 1 any other failure.
#include "BounceWindow.h"
#include "HeadlessRender.h"
#include "Materials.h"

#include "image/ImageFile.h"
#include "program/Version.h"
#include "skybox/SkyboxLoader.h"
#include "ui/Translations.h"

#include <QCommandLineParser>
#include <QDir>
#include <QGuiApplication>

#include <cmath>
#include <cstdio>
#include <exception>
#include <optional>

using namespace rt;
using namespace rt::bounce;

namespace {

constexpr int exitFailure = 1;
constexpr int exitBadArguments = 2;
constexpr int maxSide = 8192;

// Arguments that cannot be used; what() is the one message for stderr.
class BadArguments : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct Arguments {
    std::optional<QString> renderPath;
    std::optional<QString> screenshotPath;
    int screenshotFrames = 30;
    std::string language; // --lang; empty: the system locale's
    FrameRequest request;
};

double parseNumber(const QString &text, const char *option)
{
    bool ok = false;
    const double value = text.toDouble(&ok);
    if (!ok || !std::isfinite(value))
        throw BadArguments(std::string("--") + option + " wants a number, not '" + text.toStdString() + "'");
    return value;
}

void parseSize(const QString &text, FrameRequest &request)
{
    const QStringList parts = text.split(QLatin1Char('x'));
    bool okWidth = false, okHeight = false;
    const int width = parts.size() == 2 ? parts[0].toInt(&okWidth) : 0;
    const int height = parts.size() == 2 ? parts[1].toInt(&okHeight) : 0;
    if (!okWidth || !okHeight || width < 1 || height < 1 || width > maxSide || height > maxSide)
        throw BadArguments(
            "--size wants WxH with 1 <= W, H <= " + std::to_string(maxSide) + ", not '" + text.toStdString() + "'");
    request.width = width;
    request.height = height;
}

// The skybox list key s steps through: the bundled ones, and in front of them NAME when
// it is a folder of its own; the first shown is NAME's.
void chooseSkybox(const QString &name, SceneOptions &scene)
{
    scene.skyboxFolders = bundledSkyboxFolders();
    if (name.isEmpty())
        return;
    const auto folder = findSkyboxFolder(name.toStdString(), QDir::currentPath().toStdString());
    if (!folder)
        throw BadArguments("--skybox '" + name.toStdString() + "' is neither a folder nor a bundled skybox");
    for (std::size_t i = 0; i < scene.skyboxFolders.size(); ++i) {
        if (QDir(QString::fromStdString(scene.skyboxFolders[i])) == QDir(QString::fromStdString(*folder))) {
            scene.skybox = static_cast<int>(i);
            return;
        }
    }
    scene.skyboxFolders.insert(scene.skyboxFolders.begin(), *folder);
    scene.skybox = 0;
}

Arguments parseArguments(QCommandLineParser &parser, const QStringList &argv)
{
    const QCommandLineOption render(QStringLiteral("render"),
        QStringLiteral("Render one frame headlessly to OUT (.png, .exr, ...) and exit."), QStringLiteral("OUT"));
    const QCommandLineOption size(
        QStringLiteral("size"), QStringLiteral("Frame size for --render (default 640x480)."), QStringLiteral("WxH"));
    const QCommandLineOption time(QStringLiteral("time"),
        QStringLiteral("Simulated seconds since the drop for --render (default 0)."), QStringLiteral("T"));
    const QCommandLineOption material(QStringLiteral("material"),
        QStringLiteral("Material 1-5: chrome, brass, bronze, obsidian, "
                       "cyan-magenta-yellow (default 1)."),
        QStringLiteral("K"));
    const QCommandLineOption lightAngle(QStringLiteral("light-angle"),
        QStringLiteral("The light's angle on its circle, degrees (default 0)."), QStringLiteral("A"));
    const QCommandLineOption skybox(QStringLiteral("skybox"),
        QStringLiteral("Bundled skybox name or folder of px nx py ny pz nz faces."), QStringLiteral("NAME"));
    const QCommandLineOption backend(QStringLiteral("backend"),
        QStringLiteral("Headless GL for --render: egl (default) or osmesa."), QStringLiteral("egl|osmesa"));
    const QCommandLineOption lang(QStringLiteral("lang"),
        QStringLiteral("The window's language: zh_CN (Chinese) or en (default: the system locale's)."),
        QStringLiteral("zh_CN|en"));
    QCommandLineOption screenshot(QStringLiteral("screenshot"),
        QStringLiteral("Save the window's frame to FILE and exit."), QStringLiteral("FILE"));
    QCommandLineOption frames(
        QStringLiteral("frames"), QStringLiteral("Frames to show before --screenshot."), QStringLiteral("N"));
    screenshot.setFlags(QCommandLineOption::HiddenFromHelp);
    frames.setFlags(QCommandLineOption::HiddenFromHelp);

    parser.setApplicationDescription(
        QStringLiteral("The bouncing ball with five materials, floor reflection, shadow, movable light and a "
                       "skybox.\nKeys: space pause, 1-5 material, left/right light, s skybox, e endless "
                       "bounce, r restart, F1 help, Esc quit."));
    parser.addHelpOption();
    parser.addOption(QCommandLineOption(QStringLiteral("version"), QStringLiteral("Show the program's version.")));
    parser.addOptions({render, size, time, material, lightAngle, skybox, backend, lang, screenshot, frames});
    if (!parser.parse(argv))
        throw BadArguments(parser.errorText().toStdString());
    if (!parser.positionalArguments().isEmpty())
        throw BadArguments("unexpected argument '" + parser.positionalArguments().first().toStdString() + "'");

    Arguments args;
    FrameRequest &request = args.request;
    if (parser.isSet(render))
        args.renderPath = parser.value(render);
    if (parser.isSet(screenshot))
        args.screenshotPath = parser.value(screenshot);
    if (args.renderPath && args.screenshotPath)
        throw BadArguments("--render and --screenshot exclude each other");
    for (const QCommandLineOption *headlessOnly : {&size, &time, &backend}) {
        if (parser.isSet(*headlessOnly) && !args.renderPath)
            throw BadArguments("--" + headlessOnly->names().first().toStdString() + " needs --render");
    }
    if (parser.isSet(size))
        parseSize(parser.value(size), request);
    if (parser.isSet(time)) {
        request.time = parseNumber(parser.value(time), "time");
        if (request.time < 0.0 || request.time > 1e9)
            throw BadArguments("--time wants seconds in [0, 1e9]");
    }
    if (parser.isSet(material)) {
        bool ok = false;
        const int k = parser.value(material).toInt(&ok);
        if (!ok || k < 1 || k > materialCount)
            throw BadArguments("--material wants 1 to 5, not '" + parser.value(material).toStdString() + "'");
        request.scene.material = k - 1;
    }
    if (parser.isSet(lightAngle))
        request.scene.lightAngleDegrees = static_cast<float>(parseNumber(parser.value(lightAngle), "light-angle"));
    if (parser.isSet(backend)) {
        const auto parsed = parseBackend(parser.value(backend).toStdString());
        if (!parsed)
            throw BadArguments("--backend wants egl or osmesa, not '" + parser.value(backend).toStdString() + "'");
        request.backend = *parsed;
    }
    if (parser.isSet(frames)) {
        bool ok = false;
        args.screenshotFrames = parser.value(frames).toInt(&ok);
        if (!ok || args.screenshotFrames < 1)
            throw BadArguments("--frames wants a positive count");
    }
    if (parser.isSet(lang)) {
        if (args.renderPath)
            throw BadArguments("--lang is the window's language; --render writes no text");
        if (!isUiLanguage(parser.value(lang)))
            throw BadArguments("--lang wants zh_CN or en, not '" + parser.value(lang).toStdString() + "'");
        args.language = parser.value(lang).toStdString();
    }
    chooseSkybox(parser.value(skybox), request.scene);
    return args;
}

int renderHeadless(const Arguments &args)
{
    writeImage(args.renderPath->toStdString(), renderFrame(args.request));
    return 0;
}

int runWindow(int argc, char **argv, const Arguments &args)
{
    QGuiApplication app(argc, argv);
    const QString language = chooseUiLanguage(args.language);
    if (!installUiTranslation(language))
        std::fprintf(
            stderr, "bounce_demo: the %s translation is not built in; showing English\n", qPrintable(language));
    BounceWindow window(args.request.scene);
    int status = 0;
    QObject::connect(&window, &BounceWindow::failed, [&](const QString &message) {
        std::fprintf(stderr, "bounce_demo: %s\n", qPrintable(message));
        status = exitFailure;
        app.quit();
    });
    if (args.screenshotPath) {
        QObject::connect(&window, &BounceWindow::frameCaptured, [&] {
            try {
                writeImage(args.screenshotPath->toStdString(), window.capturedFrame());
            } catch (const std::exception &e) {
                std::fprintf(stderr, "bounce_demo: %s\n", e.what());
                status = exitFailure;
            }
            app.quit();
        });
        window.requestFrameCapture(args.screenshotFrames);
    }
    window.resize(960, 540);
    window.show();
    const int appStatus = app.exec();
    return status != 0 ? status : appStatus;
}

} // namespace

int main(int argc, char **argv)
{
    QStringList argvList;
    for (int i = 0; i < argc; ++i)
        argvList << QString::fromLocal8Bit(argv[i]);

    QCommandLineParser parser;
    Arguments args;
    try {
        args = parseArguments(parser, argvList);
    } catch (const BadArguments &e) {
        std::fprintf(stderr, "bounce_demo: %s (see --help)\n", e.what());
        return exitBadArguments;
    } catch (const std::exception &e) {
        std::fprintf(stderr, "bounce_demo: %s\n", e.what());
        return exitFailure;
    }
    if (parser.isSet(QStringLiteral("version"))) {
        std::printf("bounce_demo %s\n", rt::versionText().c_str());
        return 0;
    }
    if (parser.isSet(QStringLiteral("help"))) {
        // helpText() names the program through the application object.
        const QCoreApplication app(argc, argv);
        std::fputs(qPrintable(parser.helpText()), stdout);
        return 0;
    }
    try {
        return args.renderPath ? renderHeadless(args) : runWindow(argc, argv, args);
    } catch (const std::exception &e) {
        std::fprintf(stderr, "bounce_demo: %s\n", e.what());
        return exitFailure;
    }
}
