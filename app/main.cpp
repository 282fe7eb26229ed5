// raytrace: the command-line entry point (docs/cli.md).
//   raytrace [SCENE]                 the RayWindow; with no display, a headless render
//   raytrace --render SCENE ...      GLSL tracer, headless (EGL or OSMesa)
//   raytrace --reference SCENE ...   CPU reference tracer
//   raytrace --explain X,Y [SCENE]   one pixel's ray tree, printed (app/cli/ExplainCommand)
//   raytrace --bench SCENE...        accuracy knobs against time (app/bench)
//   raytrace --bench --scaling       time against the number of spheres, beside POV-Ray (app/bench)
//   raytrace --ball-field N -o OUT   writes the generated ball-field sample scene (app/bench)
#include "bench/BenchCommand.h"
#include "cli/CommandLine.h"
#include "cli/ExplainCommand.h"
#include "cli/RenderCommands.h"
#include "platform/SystemFacts.h"
#include "program/Version.h"
#include "window/WindowMain.h"

#include <QCoreApplication>

#include <filesystem>
#include <iostream>

namespace {

// Without a display the window cannot open; the user still gets the picture.
int renderWithoutDisplay(const rt::CliOptions &windowOptions)
{
    rt::CliOptions render = windowOptions;
    render.mode = rt::CliOptions::Mode::Render;
    render.outputPath = "raytrace-view.png";
    render.width = 640;
    render.height = 480;
    std::cerr << "raytrace: no display (DISPLAY is not set); rendering the scene headlessly instead" << std::endl;
    const int status = rt::runRender(render);
    if (status == 0)
        std::cout << "raytrace: wrote " << std::filesystem::absolute(render.outputPath).string() << " (640x480)"
                  << std::endl;
    return status;
}

} // namespace

int main(int argc, char **argv)
{
    QStringList arguments;
    for (int i = 0; i < argc; ++i)
        arguments << QString::fromLocal8Bit(argv[i]);
    rt::CliOptions options;
    try {
        options = rt::parseCommandLine(arguments);
    } catch (const rt::UsageError &e) {
        std::cerr << "raytrace: " << e.what() << "\n(see raytrace --help)" << std::endl;
        return 2;
    }
    switch (options.mode) {
    case rt::CliOptions::Mode::Help:
        std::cout << rt::usageText();
        return 0;
    case rt::CliOptions::Mode::Version:
        std::cout << "raytrace " << rt::versionText() << std::endl;
        return 0;
    case rt::CliOptions::Mode::Render:
        return rt::runRender(options);
    case rt::CliOptions::Mode::Reference:
        return rt::runReference(options);
    case rt::CliOptions::Mode::Explain:
        return rt::runExplain(options);
    case rt::CliOptions::Mode::Bench:
        return rt::runBench(options);
    case rt::CliOptions::Mode::BallField:
        return rt::writeBallField(options);
    case rt::CliOptions::Mode::Window:
        break;
    }
    if (!rt::platform::hasDisplay())
        return renderWithoutDisplay(options);
    return rt::runWindow({options.scenePath, options.language, options.specialize}, argc, argv);
}
