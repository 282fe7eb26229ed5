#include "cli/CommandLine.h"

#include "image/ImageFile.h"
#include "scene/Scene.h"

#include <QCommandLineParser>
#include <QRegularExpression>

namespace rt {

namespace {

struct Parser {
    QCommandLineParser parser;
    QCommandLineOption render {
        QStringLiteral("render"), QStringLiteral("Render SCENE headlessly with glsl.frag."), QStringLiteral("SCENE")};
    QCommandLineOption reference {QStringLiteral("reference"),
        QStringLiteral("Render SCENE with the CPU reference tracer (double precision)."), QStringLiteral("SCENE")};
    QCommandLineOption output {{QStringLiteral("o"), QStringLiteral("output")},
        QStringLiteral("Output image (.png 8-bit clamped, .exr float)."), QStringLiteral("OUT")};
    QCommandLineOption size {
        QStringLiteral("size"), QStringLiteral("Image size, e.g. 640x480."), QStringLiteral("WxH")};
    QCommandLineOption backend {QStringLiteral("backend"), QStringLiteral("Headless GL: egl (default) or osmesa."),
        QStringLiteral("egl|osmesa")};
    QCommandLineOption frames {
        QStringLiteral("frames"), QStringLiteral("Render N times; the first is warm-up."), QStringLiteral("N")};
    QCommandLineOption stats {
        QStringLiteral("stats"), QStringLiteral("Print one JSON object of timings and features.")};
    QCommandLineOption noSpecialize {
        QStringLiteral("no-specialize"), QStringLiteral("Compile every shader effect in, whatever the scene uses.")};
    QCommandLineOption threads {
        QStringLiteral("threads"), QStringLiteral("CPU reference threads (0: all cores)."), QStringLiteral("N")};
    QCommandLineOption help {{QStringLiteral("h"), QStringLiteral("help")}, QStringLiteral("Show this help.")};

    Parser()
    {
        parser.setApplicationDescription(QStringLiteral("GLSL ray tracer of balls, planes and boxes in a skybox."));
        parser.addOptions({render, reference, output, size, backend, frames, stats, noSpecialize, threads, help});
        parser.addPositionalArgument(
            QStringLiteral("SCENE"), QStringLiteral("Scene to open in the window (default: the built-in scene)."));
    }
};

int positiveInt(const QString &text, const char *option, int maximum)
{
    bool ok = false;
    const int value = text.toInt(&ok);
    if (!ok || value < 1 || value > maximum)
        throw UsageError(std::string("--") + option + " needs a whole number from 1 to " + std::to_string(maximum)
            + ", got \"" + text.toStdString() + "\"");
    return value;
}

} // namespace

std::string usageText()
{
    Parser p;
    return p.parser.helpText().toStdString();
}

CliOptions parseCommandLine(const QStringList &arguments)
{
    Parser p;
    if (!p.parser.parse(arguments))
        throw UsageError(p.parser.errorText().toStdString());
    CliOptions options;
    if (p.parser.isSet(p.help)) {
        options.mode = CliOptions::Mode::Help;
        return options;
    }
    const bool render = p.parser.isSet(p.render), reference = p.parser.isSet(p.reference);
    if (render && reference)
        throw UsageError("--render and --reference exclude each other");
    const QStringList positional = p.parser.positionalArguments();

    if (!render && !reference) {
        for (const auto *headlessOnly : {&p.output, &p.size, &p.backend, &p.frames, &p.stats})
            if (p.parser.isSet(*headlessOnly))
                throw UsageError("--" + headlessOnly->names().last().toStdString() + " needs --render or --reference");
        if (positional.size() > 1)
            throw UsageError("the window opens one scene, got " + std::to_string(positional.size()));
        options.mode = CliOptions::Mode::Window;
        options.scenePath = positional.isEmpty() ? std::string() : positional.first().toStdString();
        options.specialize = !p.parser.isSet(p.noSpecialize);
        return options;
    }

    options.mode = render ? CliOptions::Mode::Render : CliOptions::Mode::Reference;
    options.scenePath = p.parser.value(render ? p.render : p.reference).toStdString();
    if (!positional.isEmpty())
        throw UsageError("unexpected argument \"" + positional.first().toStdString() + "\"");
    if (!p.parser.isSet(p.output))
        throw UsageError("-o OUT is required with --render and --reference");
    options.outputPath = p.parser.value(p.output).toStdString();
    if (!canWriteImageFormat(options.outputPath))
        throw UsageError("cannot write an image format for \"" + options.outputPath + "\" (use .png or .exr)");
    if (!p.parser.isSet(p.size))
        throw UsageError("--size WxH is required with --render and --reference");
    static const QRegularExpression sizePattern(QStringLiteral("^(\\d{1,5})x(\\d{1,5})$"));
    const QRegularExpressionMatch size = sizePattern.match(p.parser.value(p.size));
    if (!size.hasMatch())
        throw UsageError("--size wants WxH, e.g. 640x480, got \"" + p.parser.value(p.size).toStdString() + "\"");
    options.width = positiveInt(size.captured(1), "size width", limits::maxImageSide * 4);
    options.height = positiveInt(size.captured(2), "size height", limits::maxImageSide * 4);
    if (p.parser.isSet(p.frames))
        options.frames = positiveInt(p.parser.value(p.frames), "frames", 100000);
    options.stats = p.parser.isSet(p.stats);
    options.specialize = !p.parser.isSet(p.noSpecialize);
    if (p.parser.isSet(p.backend)) {
        if (reference)
            throw UsageError("--backend applies to --render; the reference tracer runs on the CPU");
        const auto backend = parseBackend(p.parser.value(p.backend).toStdString());
        if (!backend)
            throw UsageError("--backend is egl or osmesa, got \"" + p.parser.value(p.backend).toStdString() + "\"");
        options.backend = *backend;
    }
    if (p.parser.isSet(p.threads)) {
        bool ok = false;
        options.threads = p.parser.value(p.threads).toInt(&ok);
        if (!ok || options.threads < 0 || options.threads > 256)
            throw UsageError("--threads needs a whole number from 0 to 256");
    }
    return options;
}

} // namespace rt
