#include "cli/CommandLine.h"

#include "cli/CliModes.h"
#include "cli/FramePattern.h"
#include "image/ImageFile.h"
#include "scene/BuiltinScene.h"
#include "scene/Scene.h"
#include "skybox/SkyboxLoader.h"
#include "ui/Translations.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDir>
#include <QRegularExpression>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>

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
    QCommandLineOption backend {QStringLiteral("backend"),
        QStringLiteral("Headless GL: egl, osmesa or qt (default: the first of them that works, in that order)."),
        QStringLiteral("egl|osmesa|qt")};
    QCommandLineOption frames {
        QStringLiteral("frames"), QStringLiteral("Render N times; the first is warm-up."), QStringLiteral("N")};
    QCommandLineOption stats {
        QStringLiteral("stats"), QStringLiteral("Print one JSON object of timings and features.")};
    QCommandLineOption noSpecialize {
        QStringLiteral("no-specialize"), QStringLiteral("Compile every shader effect in, whatever the scene uses.")};
    QCommandLineOption threads {
        QStringLiteral("threads"), QStringLiteral("CPU reference threads (0: all cores)."), QStringLiteral("N")};
    QCommandLineOption time {
        QStringLiteral("time"), QStringLiteral("Trace a moving scene at T seconds (default 0)."), QStringLiteral("T")};
    // Two values (FPS DURATION): joinSequenceValues makes them one before parsing.
    QCommandLineOption sequence {QStringLiteral("sequence"),
        QStringLiteral("Write the frames of DURATION seconds at FPS frames per second from --time, to -o's "
                       "frame-number pattern (e.g. frames/ball_%04d.png)."),
        QStringLiteral("FPS DURATION")};
    QCommandLineOption lang {QStringLiteral("lang"),
        QStringLiteral("The window's language: zh_CN (Chinese) or en (default: the system locale's)."),
        QStringLiteral("zh_CN|en")};
    QCommandLineOption view {QStringLiteral("view"),
        QStringLiteral("What to write: shaded (default), heatmap, normals, depth or id (docs/views.md)."),
        QStringLiteral("NAME")};
    QCommandLineOption effectsOff {QStringLiteral("effects-off"),
        QStringLiteral("Trace without these effects: reflection, refraction, shadows, local (docs/views.md)."),
        QStringLiteral("LIST")};
    QCommandLineOption camera {QStringLiteral("camera"),
        QStringLiteral("Trace through the camera of FILE: a kept view (.json) or a screenshot (.png) (docs/cli.md)."),
        QStringLiteral("FILE")};
    QCommandLineOption explain {QStringLiteral("explain"),
        QStringLiteral("Print the ray tree of pixel X,Y of SCENE (default: the built-in scene; --size default "
                       "640x480): every ray the queue traced, as a table (docs/cli.md)."),
        QStringLiteral("X,Y")};
    QCommandLineOption json {QStringLiteral("json"), QStringLiteral("--explain: print the tree as JSON instead.")};
    QCommandLineOption rayTree {QStringLiteral("ray-tree"),
        QStringLiteral("--render, --reference: draw the ray tree of pixel X,Y over the image."), QStringLiteral("X,Y")};
    QCommandLineOption help {{QStringLiteral("h"), QStringLiteral("help")}, QStringLiteral("Show this help.")};
    QCommandLineOption version {QStringLiteral("version"), QStringLiteral("Show the program's version.")};
    // --bench SCENE... (app/bench)
    QCommandLineOption bench {QStringLiteral("bench"),
        QStringLiteral("Sweep the accuracy knobs of each SCENE against time per frame (docs/accuracy-costs.md).")};
    QCommandLineOption out {QStringLiteral("out"),
        QStringLiteral("--bench: folder for bench.csv, bench.md, bench.png (default bench-out)."),
        QStringLiteral("DIR")};
    QCommandLineOption rounds {QStringLiteral("rounds"),
        QStringLiteral("--bench: timed frames per variant (default 5)."), QStringLiteral("N")};
    QCommandLineOption knobs {QStringLiteral("knobs"),
        QStringLiteral("--bench: only these knobs, e.g. max_depth,samples_per_pixel."), QStringLiteral("LIST")};
    QCommandLineOption scaling {QStringLiteral("scaling"),
        QStringLiteral("--bench: time per frame against the number of spheres, on generated scenes, beside POV-Ray.")};
    QCommandLineOption counts {QStringLiteral("counts"),
        QStringLiteral("--bench --scaling: the numbers of spheres (default 8,64,256,1024,4096,16384)."),
        QStringLiteral("LIST")};
    QCommandLineOption noPovRay {QStringLiteral("no-povray"),
        QStringLiteral("--bench --scaling or --mesh: do not time POV-Ray beside the tracer.")};
    QCommandLineOption mesh {QStringLiteral("mesh"),
        QStringLiteral("--bench: time per frame of a generated glass mesh on the showcase floor, beside POV-Ray.")};
    QCommandLineOption triangles {QStringLiteral("triangles"),
        QStringLiteral("--bench --mesh: about how many triangles the mesh has (default 100000)."), QStringLiteral("N")};
    QCommandLineOption load {QStringLiteral("load"),
        QStringLiteral("--bench --mesh: time the mesh's loading, building, uploading and first frame, and a reload "
                       "that edits its light.")};
    QCommandLineOption ballField {QStringLiteral("ball-field"),
        QStringLiteral("Write the generated sample scene of N small balls around three large ones to -o OUT.json."),
        QStringLiteral("N")};

    Parser()
    {
        parser.setApplicationDescription(QStringLiteral("GLSL ray tracer of balls, planes and boxes in a skybox."));
        parser.addOptions(all());
        parser.addPositionalArgument(QStringLiteral("SCENE"),
            QStringLiteral("Scene to open in the window (default: the built-in scene); --bench: the scenes to sweep."));
    }

    // Every option, in the order --help lists them.
    QList<QCommandLineOption> all() const
    {
        return {render, reference, output, size, backend, frames, stats, noSpecialize, threads, lang, view, effectsOff,
            camera, explain, json, rayTree, help, version, time, sequence, bench, out, rounds, knobs, scaling, counts,
            noPovRay, mesh, triangles, load, ballField};
    }

    bool isSet(const std::string &longName) const { return parser.isSet(QString::fromStdString(longName)); }

    // The option of that long name; the mode table names only options that exist.
    QCommandLineOption option(const std::string &longName) const
    {
        for (const QCommandLineOption &option : all())
            if (option.names().last().toStdString() == longName)
                return option;
        throw std::logic_error("the mode table names an option raytrace does not have: " + longName);
    }
};

// An option as messages name it: "--threads", "-o/--output".
std::string displayName(const QCommandLineOption &option)
{
    QStringList names;
    for (const QString &name : option.names())
        names << (name.size() == 1 ? QStringLiteral("-") : QStringLiteral("--")) + name;
    return names.join(QLatin1Char('/')).toStdString();
}

std::string longName(const QCommandLineOption &option)
{
    return option.names().last().toStdString();
}

// The modes that take option, for the message that refuses it elsewhere.
std::string modesTaking(const std::string &option)
{
    std::string names;
    for (const CliMode &mode : cliModes())
        if (mode.takes(option))
            names += (names.empty() ? "" : ", ") + mode.name;
    return names;
}

// Refuses every option given that mode does not take (cli/CliModes.h), those that
// choose another mode first: "--render is not used with --bench" says more than the
// first of --render's own options would.
void refuseOptionsNotTaken(const Parser &p, const CliMode &mode)
{
    const QList<QCommandLineOption> options = p.all();
    for (const bool selectors : {true, false})
        for (const QCommandLineOption &option : options) {
            const std::string name = longName(option);
            if (isModeSelector(name) != selectors || !p.isSet(name) || mode.takes(name))
                continue;
            // Where it is used, unless that is only the mode it chooses ("--render").
            const std::string elsewhere = modesTaking(name);
            const bool sayWhere = !elsewhere.empty() && elsewhere != "--" + name;
            throw UsageError(displayName(option) + " is not used with " + mode.name
                + (sayWhere ? "; it is used with " + elsewhere : std::string()));
        }
    const QStringList scenes = p.parser.positionalArguments();
    if (mode.maxScenes == 0 && !scenes.isEmpty())
        throw UsageError(
            "unexpected argument \"" + scenes.first().toStdString() + "\": " + mode.name + " takes no SCENE after it");
    if (mode.maxScenes == 1 && scenes.size() > 1)
        throw UsageError(mode.name + " takes one SCENE, got " + std::to_string(scenes.size()));
}

// The most spheres --counts and --ball-field generate: a scene file of about 7 MB.
constexpr int maxGeneratedSpheres = 100000;

int positiveInt(const QString &text, const char *option, int maximum)
{
    bool ok = false;
    const int value = text.toInt(&ok);
    if (!ok || value < 1 || value > maximum)
        throw UsageError(std::string("--") + option + " needs a whole number from 1 to " + std::to_string(maximum)
            + ", got \"" + text.toStdString() + "\"");
    return value;
}

void parseSize(const QString &text, CliOptions &options)
{
    static const QRegularExpression sizePattern(QStringLiteral("^(\\d{1,5})x(\\d{1,5})$"));
    const QRegularExpressionMatch size = sizePattern.match(text);
    if (!size.hasMatch())
        throw UsageError("--size wants WxH, e.g. 640x480, got \"" + text.toStdString() + "\"");
    options.width = positiveInt(size.captured(1), "size width", limits::maxImageSide * 4);
    options.height = positiveInt(size.captured(2), "size height", limits::maxImageSide * 4);
}

// The separator of --sequence's two values once joined: no command-line text has it.
const QChar sequenceSeparator(0x1f);

// QCommandLineParser gives an option one value; --sequence takes two, which are
// joined into one here. A missing value is left for the check after parsing.
QStringList joinSequenceValues(QStringList arguments)
{
    for (int i = 1; i + 2 < arguments.size(); ++i) {
        if (arguments[i] == QLatin1String("--sequence")) {
            arguments[i + 1] += sequenceSeparator + arguments[i + 2];
            arguments.removeAt(i + 2);
        }
    }
    return arguments;
}

// A finite number from text in (lowest, highest], or [lowest, highest] when lowest
// is allowed; the message names the option and what it wants.
double numberOption(const QString &text, const std::string &what, double lowest, bool lowestAllowed, double highest)
{
    bool ok = false;
    const double value = text.toDouble(&ok);
    const bool inRange = lowestAllowed ? value >= lowest : value > lowest;
    if (!ok || !std::isfinite(value) || !inRange || value > highest)
        throw UsageError(what + ", got \"" + text.toStdString() + "\"");
    return value;
}

// --time T and --sequence FPS DURATION (render and reference alike).
void parseTime(const Parser &p, CliOptions &options)
{
    constexpr double maxSeconds = 1e9;
    if (p.parser.isSet(p.time))
        options.time = numberOption(p.parser.value(p.time), "--time needs seconds >= 0", 0.0, true, maxSeconds);
    if (!p.parser.isSet(p.sequence))
        return;
    const QStringList values = p.parser.value(p.sequence).split(sequenceSeparator);
    if (values.size() != 2)
        throw UsageError("--sequence needs two values: FPS DURATION, e.g. --sequence 24 2");
    constexpr double maxFps = 1000.0;
    options.sequenceFps
        = numberOption(values[0], "--sequence FPS needs frames per second > 0 and <= 1000", 0.0, false, maxFps);
    options.sequenceDuration = numberOption(values[1], "--sequence DURATION needs seconds > 0", 0.0, false, maxSeconds);
    constexpr int maxFrames = 100000;
    const int frames = sequenceFrameCount(options.sequenceFps, options.sequenceDuration);
    if (frames > maxFrames)
        throw UsageError("--sequence " + values[0].toStdString() + " " + values[1].toStdString() + " makes "
            + std::to_string(frames) + " frames, more than the limit of " + std::to_string(maxFrames));
    for (const auto *notSequence : {&p.frames, &p.stats})
        if (p.parser.isSet(*notSequence))
            throw UsageError("--" + notSequence->names().last().toStdString() + " does not apply to --sequence");
    // Refused here, before any rendering, like an unknown extension.
    const FramePattern pattern(options.outputPath);
    if (!canWriteImageFormat(pattern.fileName(0)))
        throw UsageError("cannot write an image format for \"" + options.outputPath + "\" (use .png or .exr)");
}

Backend parseBackendOption(const QString &text)
{
    const auto backend = parseBackend(text.toStdString());
    if (!backend)
        throw UsageError("--backend is egl, osmesa or qt, got \"" + text.toStdString() + "\"");
    return *backend;
}

// --bench --scaling [--counts LIST] [--no-povray]: generated scenes (no SCENE, no knobs:
// the mode table refuses them).
void parseScaling(const Parser &p, CliOptions &options)
{
    options.width = 640;
    options.height = 480;
    options.povRay = !p.parser.isSet(p.noPovRay);
    if (p.parser.isSet(p.counts)) {
        options.scalingCounts.clear();
        for (const QString &count : p.parser.value(p.counts).split(QLatin1Char(','), Qt::SkipEmptyParts))
            options.scalingCounts.push_back(positiveInt(count.trimmed(), "counts", maxGeneratedSpheres));
        if (options.scalingCounts.empty())
            throw UsageError("--counts needs at least one number of spheres");
    }
}

// --bench --mesh [--triangles N] [--no-povray]: a generated scene (no SCENE, no knobs).
void parseMesh(const Parser &p, CliOptions &options)
{
    options.width = 640;
    options.height = 480;
    options.povRay = !p.parser.isSet(p.noPovRay);
    if (p.parser.isSet(p.triangles))
        options.meshTriangles = positiveInt(p.parser.value(p.triangles), "triangles", limits::maxTriangles);
    options.benchMeshLoad = p.parser.isSet(p.load);
}

// --ball-field N -o OUT.json
CliOptions parseBallField(const Parser &p)
{
    CliOptions options;
    options.mode = CliOptions::Mode::BallField;
    options.ballFieldBalls = positiveInt(p.parser.value(p.ballField), "ball-field", maxGeneratedSpheres);
    if (!p.parser.isSet(p.output))
        throw UsageError("-o OUT.json is required with --ball-field");
    options.outputPath = p.parser.value(p.output).toStdString();
    return options;
}

// --bench SCENE... [--out DIR] [--size WxH] [--rounds N] [--knobs LIST] [--backend egl|osmesa|qt],
// --bench --scaling and --bench --mesh. The knob names are checked by the bench itself,
// which knows them.
CliOptions parseBench(const Parser &p, const CliMode &mode)
{
    CliOptions options;
    options.mode = CliOptions::Mode::Bench;
    for (const QString &scene : p.parser.positionalArguments())
        options.benchScenes.push_back(scene.toStdString());
    options.benchScaling = mode.kind == CliMode::Kind::BenchScaling;
    options.benchMesh = mode.kind == CliMode::Kind::BenchMesh;
    if (options.benchMesh) {
        parseMesh(p, options);
    } else if (options.benchScaling) {
        parseScaling(p, options);
    } else {
        if (options.benchScenes.empty())
            throw UsageError("--bench needs at least one SCENE");
        options.width = 320;
        options.height = 240;
    }
    if (p.parser.isSet(p.size))
        parseSize(p.parser.value(p.size), options);
    if (p.parser.isSet(p.out)) {
        options.benchOutDir = p.parser.value(p.out).toStdString();
        if (options.benchOutDir.empty())
            throw UsageError("--out needs a folder");
    }
    if (p.parser.isSet(p.rounds))
        options.benchRounds = positiveInt(p.parser.value(p.rounds), "rounds", 1000);
    if (p.parser.isSet(p.knobs)) {
        for (const QString &knob : p.parser.value(p.knobs).split(QLatin1Char(','), Qt::SkipEmptyParts))
            options.benchKnobs.push_back(knob.trimmed().toStdString());
        if (options.benchKnobs.empty())
            throw UsageError("--knobs needs at least one knob name");
    }
    if (p.parser.isSet(p.backend))
        options.backend = parseBackendOption(p.parser.value(p.backend));
    return options;
}

// raytrace [SCENE] [--lang zh_CN|en] [--no-specialize]
CliOptions parseWindow(const Parser &p)
{
    CliOptions options;
    options.mode = CliOptions::Mode::Window;
    const QStringList positional = p.parser.positionalArguments();
    options.scenePath = positional.isEmpty() ? std::string() : positional.first().toStdString();
    options.specialize = !p.parser.isSet(p.noSpecialize);
    if (p.parser.isSet(p.lang)) {
        const QString language = p.parser.value(p.lang);
        if (!isUiLanguage(language))
            throw UsageError("--lang is zh_CN or en, got \"" + language.toStdString() + "\"");
        options.language = language.toStdString();
    }
    return options;
}

// --render SCENE and --reference SCENE: -o OUT --size WxH and what to trace.
CliOptions parseTracer(const Parser &p, bool render)
{
    CliOptions options;
    options.mode = render ? CliOptions::Mode::Render : CliOptions::Mode::Reference;
    options.scenePath = p.parser.value(render ? p.render : p.reference).toStdString();
    if (!p.parser.isSet(p.output))
        throw UsageError("-o OUT is required with --render and --reference");
    options.outputPath = p.parser.value(p.output).toStdString();
    parseTime(p, options);
    if (options.sequenceFps == 0.0 && !canWriteImageFormat(options.outputPath))
        throw UsageError("cannot write an image format for \"" + options.outputPath + "\" (use .png or .exr)");
    if (!p.parser.isSet(p.size))
        throw UsageError("--size WxH is required with --render and --reference");
    parseSize(p.parser.value(p.size), options);
    if (p.parser.isSet(p.rayTree)) {
        if (options.sequenceFps > 0.0)
            throw UsageError("--ray-tree draws on one image and does not apply to --sequence");
        options.rayTreePixel = parsePixelArgument(p.parser.value(p.rayTree), "ray-tree", options.width, options.height);
    }
    if (p.parser.isSet(p.frames))
        options.frames = positiveInt(p.parser.value(p.frames), "frames", 100000);
    options.stats = p.parser.isSet(p.stats);
    options.specialize = !p.parser.isSet(p.noSpecialize);
    if (p.parser.isSet(p.backend))
        options.backend = parseBackendOption(p.parser.value(p.backend));
    if (p.parser.isSet(p.view)) {
        const std::string name = p.parser.value(p.view).toStdString();
        const std::optional<FrameView> view = frameViewFromName(name);
        if (!view)
            throw UsageError("--view is shaded, heatmap, normals, depth or id, got \"" + name + "\"");
        options.view = *view;
    }
    if (p.parser.isSet(p.camera)) {
        options.cameraPath = p.parser.value(p.camera).toStdString();
        if (options.cameraPath.empty())
            throw UsageError("--camera needs a file");
    }
    if (p.parser.isSet(p.effectsOff)) {
        const QStringList names = p.parser.value(p.effectsOff).split(QLatin1Char(','), Qt::SkipEmptyParts);
        if (names.isEmpty())
            throw UsageError("--effects-off needs at least one of reflection, refraction, shadows, local");
        for (const QString &name : names) {
            if (!switchEffectOff(options.effects, name.trimmed().toStdString()))
                throw UsageError("--effects-off knows reflection, refraction, shadows and local, got \""
                    + name.toStdString() + "\"");
        }
    }
    if (p.parser.isSet(p.threads)) {
        bool ok = false;
        options.threads = p.parser.value(p.threads).toInt(&ok);
        if (!ok || options.threads < 0 || options.threads > 256)
            throw UsageError("--threads needs a whole number from 0 to 256");
    }
    return options;
}

// --explain X,Y [SCENE] [--size WxH] [--camera FILE] [--time T] [--json]
CliOptions parseExplain(const Parser &p)
{
    CliOptions options;
    options.mode = CliOptions::Mode::Explain;
    const QStringList positional = p.parser.positionalArguments();
    options.scenePath = positional.isEmpty() ? std::string() : positional.first().toStdString();
    options.width = 640;
    options.height = 480;
    if (p.parser.isSet(p.size))
        parseSize(p.parser.value(p.size), options);
    options.explainPixel = parsePixelArgument(p.parser.value(p.explain), "explain", options.width, options.height);
    options.json = p.parser.isSet(p.json);
    if (p.parser.isSet(p.camera)) {
        options.cameraPath = p.parser.value(p.camera).toStdString();
        if (options.cameraPath.empty())
            throw UsageError("--camera needs a file");
    }
    parseTime(p, options);
    return options;
}

} // namespace

std::string usageText()
{
    // helpText() reads the program name from the QCoreApplication, which must exist.
    int argc = 1;
    char name[] = "raytrace";
    char *argv[] = {name, nullptr};
    const bool needsApplication = QCoreApplication::instance() == nullptr;
    std::unique_ptr<QCoreApplication> application(needsApplication ? new QCoreApplication(argc, argv) : nullptr);
    Parser p;
    // Where the bundled data was found, and the sample scenes there (the N key's list).
    std::string text = p.parser.helpText().toStdString();
    // The mode table (cli/CliModes.h): any other option is refused in that mode.
    text += "\nModes and the options each takes:\n";
    for (const CliMode &mode : cliModes()) {
        text += "  " + mode.synopsis + "\n";
        // Its other options, wrapped at 80 columns.
        std::string line;
        for (const std::string &option : mode.options) {
            if (std::find(mode.selectors.begin(), mode.selectors.end(), option) != mode.selectors.end())
                continue;
            const std::string name = displayName(p.option(option));
            if (!line.empty() && line.size() + 1 + name.size() > 80) {
                text += line + "\n";
                line.clear();
            }
            line += (line.empty() ? "      " : " ") + name;
        }
        if (!line.empty())
            text += line + "\n";
    }
    text += "\nSample scenes (" + sampleSceneDir() + "):\n";
    const QDir scenes(QString::fromStdString(sampleSceneDir()));
    for (const QString &name : scenes.entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name))
        text += "  " + name.toStdString() + "\n";
    text += "Bundled skyboxes (" + bundledSkyboxRoot() + "):";
    for (const std::string &name : bundledSkyboxNames())
        text += " " + name;
    return text + "\n";
}

int sequenceFrameCount(double fps, double duration)
{
    // ceil(fps * duration) counts k < fps * duration, but for rounding of the product:
    // the last k is checked against the times themselves.
    auto frames = static_cast<long long>(std::ceil(fps * duration));
    while (frames > 1 && static_cast<double>(frames - 1) / fps >= duration)
        --frames;
    while (static_cast<double>(frames) / fps < duration)
        ++frames;
    return static_cast<int>(std::min<long long>(frames, std::numeric_limits<int>::max()));
}

CliOptions parseCommandLine(const QStringList &arguments)
{
    Parser p;
    if (!p.parser.parse(joinSequenceValues(arguments)))
        throw UsageError(p.parser.errorText().toStdString());
    const CliMode &mode = chooseCliMode([&p](const std::string &name) { return p.isSet(name); });
    refuseOptionsNotTaken(p, mode);
    CliOptions options;
    switch (mode.kind) {
    case CliMode::Kind::Help:
        options.mode = CliOptions::Mode::Help;
        return options;
    case CliMode::Kind::Version:
        options.mode = CliOptions::Mode::Version;
        return options;
    case CliMode::Kind::Bench:
    case CliMode::Kind::BenchScaling:
    case CliMode::Kind::BenchMesh:
        return parseBench(p, mode);
    case CliMode::Kind::BallField:
        return parseBallField(p);
    case CliMode::Kind::Explain:
        return parseExplain(p);
    case CliMode::Kind::Render:
        return parseTracer(p, true);
    case CliMode::Kind::Reference:
        return parseTracer(p, false);
    case CliMode::Kind::Window:
        break;
    }
    return parseWindow(p);
}

} // namespace rt
