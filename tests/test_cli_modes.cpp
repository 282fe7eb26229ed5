// Tests for the mode table of the command line (app/cli/CliModes.h): every option that
// `raytrace --help` lists, given in every mode, is either taken (the parser accepts it
// and the mode stays the same) or refused by the program with exit status 2 and one
// message naming the option and the mode. Every pair goes through the parser; a few
// run as a process, for the exit status. The options come from --help's own output,
// so a new option cannot escape: it needs a sample value here and a row in the table.
#include "cli/CliModes.h"
#include "cli/CommandLine.h"
#include "support/TestSupport.h"

#include <QProcess>
#include <QRegularExpression>
#include <QtTest>

#include <map>
#include <set>
#include <utility>
#include <vector>

using namespace rt;

namespace {

struct Run {
    int status = -1;
    QString out, err;
};

// One option of --help: its long name, whether it takes a value.
struct HelpOption {
    QString name;
    bool takesValue = false;
};

// The "Options:" section of --help, one option a line: "  -o, --output <OUT>  ...".
std::vector<HelpOption> optionsOfHelp(const QString &help)
{
    static const QRegularExpression line(QStringLiteral("^\\s+(?:-\\w, )?--([a-z][a-z-]*)( <)?"));
    std::vector<HelpOption> options;
    bool inOptions = false;
    for (const QString &text : help.split(QLatin1Char('\n'))) {
        if (text == QLatin1String("Options:")) {
            inOptions = true;
            continue;
        }
        if (inOptions && text.trimmed().isEmpty())
            break;
        const QRegularExpressionMatch match = line.match(text);
        if (inOptions && match.hasMatch())
            options.push_back({match.captured(1), !match.captured(2).isEmpty()});
    }
    return options;
}

QString sceneFile()
{
    return test::scenesDir() + QStringLiteral("/glass_ball.json");
}

// A value each option accepts, as the arguments after it; none for a switch.
const std::map<QString, QStringList> &sampleValues()
{
    static const std::map<QString, QStringList> values {
        {QStringLiteral("render"), {sceneFile()}},
        {QStringLiteral("reference"), {sceneFile()}},
        {QStringLiteral("output"), {QStringLiteral("out.png")}},
        {QStringLiteral("size"), {QStringLiteral("8x6")}},
        {QStringLiteral("backend"), {QStringLiteral("osmesa")}},
        {QStringLiteral("frames"), {QStringLiteral("2")}},
        {QStringLiteral("stats"), {}},
        {QStringLiteral("no-specialize"), {}},
        {QStringLiteral("threads"), {QStringLiteral("2")}},
        {QStringLiteral("lang"), {QStringLiteral("zh_CN")}},
        {QStringLiteral("view"), {QStringLiteral("depth")}},
        {QStringLiteral("effects-off"), {QStringLiteral("shadows")}},
        {QStringLiteral("camera"), {QStringLiteral("kept.view.json")}},
        {QStringLiteral("explain"), {QStringLiteral("1,1")}},
        {QStringLiteral("json"), {}},
        {QStringLiteral("ray-tree"), {QStringLiteral("1,1")}},
        {QStringLiteral("help"), {}},
        {QStringLiteral("version"), {}},
        {QStringLiteral("time"), {QStringLiteral("0.5")}},
        {QStringLiteral("sequence"), {QStringLiteral("24"), QStringLiteral("1")}},
        {QStringLiteral("bench"), {}},
        {QStringLiteral("out"), {QStringLiteral("bench-dir")}},
        {QStringLiteral("rounds"), {QStringLiteral("2")}},
        {QStringLiteral("knobs"), {QStringLiteral("max_depth")}},
        {QStringLiteral("scaling"), {}},
        {QStringLiteral("counts"), {QStringLiteral("8,64")}},
        {QStringLiteral("no-povray"), {}},
        {QStringLiteral("mesh"), {}},
        {QStringLiteral("triangles"), {QStringLiteral("1000")}},
        {QStringLiteral("load"), {}},
        {QStringLiteral("ball-field"), {QStringLiteral("10")}},
    };
    return values;
}

// A complete command line of each mode, to which one option is added. The output is a
// frame-number pattern, so that --sequence is accepted too (without --sequence it is a
// file name with a % in it).
QStringList baseCommand(CliMode::Kind kind)
{
    const QString pattern = test::outputDir() + QStringLiteral("/modes_%03d.png");
    switch (kind) {
    case CliMode::Kind::Window:
        return {};
    case CliMode::Kind::Render:
        return {QStringLiteral("--render"), sceneFile(), QStringLiteral("-o"), pattern, QStringLiteral("--size"),
            QStringLiteral("8x6")};
    case CliMode::Kind::Reference:
        return {QStringLiteral("--reference"), sceneFile(), QStringLiteral("-o"), pattern, QStringLiteral("--size"),
            QStringLiteral("8x6")};
    case CliMode::Kind::Bench:
        return {QStringLiteral("--bench"), sceneFile()};
    case CliMode::Kind::BenchScaling:
        return {QStringLiteral("--bench"), QStringLiteral("--scaling")};
    case CliMode::Kind::BenchMesh:
        return {QStringLiteral("--bench"), QStringLiteral("--mesh")};
    case CliMode::Kind::BallField:
        return {QStringLiteral("--ball-field"), QStringLiteral("10"), QStringLiteral("-o"),
            test::outputDir() + QStringLiteral("/modes.json")};
    case CliMode::Kind::Explain:
        return {QStringLiteral("--explain"), QStringLiteral("1,1"), sceneFile()};
    case CliMode::Kind::Help:
        return {QStringLiteral("--help")};
    case CliMode::Kind::Version:
        return {QStringLiteral("--version")};
    }
    return {};
}

bool isSelectorOf(const CliMode &mode, const std::string &option)
{
    return std::find(mode.selectors.begin(), mode.selectors.end(), option) != mode.selectors.end();
}

// Whether adding option to mode's command chooses a mode that extends it (the window
// with --render, --bench with --scaling): that is another mode, not an option of this one.
const CliMode *extendedMode(const CliMode &mode, const std::string &option)
{
    const CliMode &chosen
        = chooseCliMode([&](const std::string &name) { return name == option || isSelectorOf(mode, name); });
    if (&chosen == &mode)
        return nullptr;
    for (const std::string &selector : mode.selectors)
        if (!isSelectorOf(chosen, selector))
            return nullptr;
    return &chosen;
}

// What parseCommandLine makes of a mode: the options' mode and the bench's sweep.
bool parsedAs(const CliOptions &options, CliMode::Kind kind)
{
    using Mode = CliOptions::Mode;
    switch (kind) {
    case CliMode::Kind::Window:
        return options.mode == Mode::Window;
    case CliMode::Kind::Render:
        return options.mode == Mode::Render;
    case CliMode::Kind::Reference:
        return options.mode == Mode::Reference;
    case CliMode::Kind::Bench:
        return options.mode == Mode::Bench && !options.benchScaling && !options.benchMesh;
    case CliMode::Kind::BenchScaling:
        return options.mode == Mode::Bench && options.benchScaling;
    case CliMode::Kind::BenchMesh:
        return options.mode == Mode::Bench && options.benchMesh;
    case CliMode::Kind::BallField:
        return options.mode == Mode::BallField;
    case CliMode::Kind::Explain:
        return options.mode == Mode::Explain;
    case CliMode::Kind::Help:
        return options.mode == Mode::Help;
    case CliMode::Kind::Version:
        return options.mode == Mode::Version;
    }
    return false;
}

QStringList withOption(const CliMode &mode, const QString &option)
{
    const auto value = sampleValues().find(option);
    return baseCommand(mode.kind) + QStringList {QStringLiteral("--") + option}
    + (value == sampleValues().end() ? QStringList() : value->second);
}

Run runRaytrace(const QStringList &arguments)
{
    QProcess process;
    process.start(QStringLiteral(RT_RAYTRACE_BINARY), arguments);
    Run run;
    if (process.waitForFinished(60000) && process.exitStatus() == QProcess::NormalExit)
        run.status = process.exitCode();
    run.out = QString::fromUtf8(process.readAllStandardOutput());
    run.err = QString::fromUtf8(process.readAllStandardError());
    return run;
}

} // namespace

class CliModesTest : public QObject {
    Q_OBJECT
    std::vector<HelpOption> m_options;

private slots:
    void initTestCase()
    {
        const Run help = runRaytrace({QStringLiteral("--help")});
        QCOMPARE(help.status, 0);
        m_options = optionsOfHelp(help.out);
        qInfo("--help lists %d options", static_cast<int>(m_options.size()));
        QVERIFY(m_options.size() > 20);
        // --help prints the mode table: each mode's command.
        for (const CliMode &mode : cliModes())
            QVERIFY2(help.out.contains(QString::fromStdString(mode.synopsis)), mode.synopsis.c_str());
    }

    void everyOptionHasASampleValueAndAMode()
    {
        for (const HelpOption &option : m_options) {
            const auto value = sampleValues().find(option.name);
            QVERIFY2(value != sampleValues().end(), qPrintable(QStringLiteral("no sample value for --") + option.name));
            QVERIFY2(value->second.isEmpty() != option.takesValue, qPrintable(option.name));
            bool taken = false;
            for (const CliMode &mode : cliModes())
                taken = taken || mode.takes(option.name.toStdString());
            QVERIFY2(taken, qPrintable(QStringLiteral("no mode takes --") + option.name));
        }
        // And the table names only options of --help.
        std::set<QString> listed;
        for (const HelpOption &option : m_options)
            listed.insert(option.name);
        for (const CliMode &mode : cliModes())
            for (const std::string &name : mode.options)
                QVERIFY2(listed.count(QString::fromStdString(name)), name.c_str());
    }

    void everyModeAndOptionIsTakenOrRefused()
    {
        // Through the parser: the program turns its UsageError into "raytrace: MESSAGE"
        // and exit status 2 (optionsRefusedInTheirModeExitWith2 runs the program).
        int accepted = 0, refused = 0, otherModes = 0;
        for (const CliMode &mode : cliModes()) {
            for (const HelpOption &option : m_options) {
                const std::string name = option.name.toStdString();
                if (extendedMode(mode, name)) {
                    ++otherModes;
                    continue;
                }
                const QStringList arguments = withOption(mode, option.name);
                const QString command = arguments.join(QLatin1Char(' '));
                QString message;
                try {
                    const CliOptions parsed = parseCommandLine(QStringList {QStringLiteral("raytrace")} + arguments);
                    QVERIFY2(mode.takes(name), qPrintable(command + QStringLiteral(": taken, not in the table")));
                    QVERIFY2(parsedAs(parsed, mode.kind), qPrintable(command));
                    ++accepted;
                    continue;
                } catch (const UsageError &e) {
                    message = QString::fromUtf8(e.what());
                }
                QVERIFY2(!mode.takes(name), qPrintable(command + QStringLiteral(" refused: ") + message));
                // One message that names the option and the mode (by its options, or as the window).
                QVERIFY2(!message.contains(QLatin1Char('\n')), qPrintable(message));
                QVERIFY2(message.contains(QStringLiteral("--") + option.name), qPrintable(command + ": " + message));
                if (mode.selectors.empty())
                    QVERIFY2(message.contains(QStringLiteral("the window")), qPrintable(command + ": " + message));
                for (const std::string &selector : mode.selectors)
                    QVERIFY2(message.contains(QStringLiteral("--") + QString::fromStdString(selector)),
                        qPrintable(command + QStringLiteral(": ") + message));
                ++refused;
            }
        }
        qInfo("%d pairs taken, %d refused, %d choose another mode", accepted, refused, otherModes);
        QVERIFY(accepted > 30);
        QVERIFY(refused > 150);
    }

    void optionsRefusedInTheirModeExitWith2_data()
    {
        // Run as a user runs them: the combinations the program once took and then
        // dropped, and one of each other mode, with the message's words.
        QTest::addColumn<QStringList>("arguments");
        QTest::addColumn<QString>("message");
        const QString scene = sceneFile();
        const QString png = test::outputDir() + QStringLiteral("/ignored.png");
        const QStringList render {QStringLiteral("--render"), scene, QStringLiteral("-o"), png,
            QStringLiteral("--size"), QStringLiteral("8x6")};
        const QStringList reference {QStringLiteral("--reference"), scene, QStringLiteral("-o"), png,
            QStringLiteral("--size"), QStringLiteral("8x6")};
        const QStringList ballField {QStringLiteral("--ball-field"), QStringLiteral("10"), QStringLiteral("-o"),
            test::outputDir() + QStringLiteral("/ignored.json")};
        QTest::newRow("window --threads") << QStringList {QStringLiteral("--threads"), QStringLiteral("4"), scene}
                                          << QStringLiteral("--threads is not used with the window");
        QTest::newRow("render --threads") << render + QStringList {QStringLiteral("--threads"), QStringLiteral("4")}
                                          << QStringLiteral("--threads is not used with --render");
        QTest::newRow("reference --no-specialize") << reference + QStringList {QStringLiteral("--no-specialize")}
                                                   << QStringLiteral("--no-specialize is not used with --reference");
        const std::pair<const char *, QStringList> ballFieldOptions[] = {
            {"lang", {QStringLiteral("en")}},
            {"view", {QStringLiteral("depth")}},
            {"camera", {QStringLiteral("kept.view.json")}},
            {"time", {QStringLiteral("1")}},
            {"out", {QStringLiteral("dir")}},
            {"rounds", {QStringLiteral("3")}},
        };
        for (const auto &[option, value] : ballFieldOptions)
            QTest::newRow(qPrintable(QStringLiteral("ball-field --") + QLatin1String(option)))
                << ballField + QStringList {QStringLiteral("--") + QLatin1String(option)} + value
                << QStringLiteral("--%1 is not used with --ball-field").arg(QLatin1String(option));
        QTest::newRow("bench --view") << QStringList {QStringLiteral("--bench"), scene, QStringLiteral("--view"),
            QStringLiteral("depth")} << QStringLiteral("--view is not used with --bench;");
        QTest::newRow("scaling --knobs") << QStringList {QStringLiteral("--bench"), QStringLiteral("--scaling"),
            QStringLiteral("--knobs"), QStringLiteral("max_depth")}
                                         << QStringLiteral("--knobs is not used with --bench --scaling");
        QTest::newRow("mesh --counts") << QStringList {QStringLiteral("--bench"), QStringLiteral("--mesh"),
            QStringLiteral("--counts"), QStringLiteral("8")}
                                       << QStringLiteral("--counts is not used with --bench --mesh");
        QTest::newRow("help --size") << QStringList {QStringLiteral("--help"), QStringLiteral("--size"),
            QStringLiteral("8x6")} << QStringLiteral("--size is not used with --help");
        QTest::newRow("render --bench") << render + QStringList {QStringLiteral("--bench")}
                                        << QStringLiteral("--render is not used with --bench");
    }

    void optionsRefusedInTheirModeExitWith2()
    {
        QFETCH(QStringList, arguments);
        QFETCH(QString, message);
        const Run run = runRaytrace(arguments);
        const QString first = run.err.split(QLatin1Char('\n')).value(0);
        qInfo("%s", qPrintable(first));
        QCOMPARE(run.status, 2);
        QVERIFY2(first.startsWith(QStringLiteral("raytrace: ")) && first.contains(message), qPrintable(run.err));
    }

    void noSpecializeReachesTheWindow()
    {
        // Taken in the window's mode and passed on (the window compiles every effect in;
        // tests/test_ray_window checks what it shows).
        const CliOptions window = parseCommandLine({QStringLiteral("raytrace"), QStringLiteral("--no-specialize")});
        QCOMPARE(window.mode, CliOptions::Mode::Window);
        QVERIFY(!window.specialize);
        QVERIFY(parseCommandLine({QStringLiteral("raytrace")}).specialize);
    }
};

QTEST_GUILESS_MAIN(CliModesTest)
#include "test_cli_modes.moc"
