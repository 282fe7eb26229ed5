#include "shader/ShaderSource.h"

#include "shader/ViewDefines.h"

#include <QFile>
#include <QRegularExpression>
#include <QString>

// Resources in a static library are registered explicitly (the linker would otherwise
// drop the unreferenced initialiser); outside any namespace, as Qt requires.
static void registerShaderResources()
{
    Q_INIT_RESOURCE(shaders);
}

namespace rt {

namespace {

constexpr int maxIncludeDepth = 8; // the shaders nest one level; more means a cycle

QString readShaderFile(const QString &name)
{
    static const bool registered = (registerShaderResources(), true);
    (void)registered;
    QFile file(QStringLiteral(":/shaders/") + name);
    if (!file.open(QIODevice::ReadOnly))
        throw ShaderSourceError("shader source " + name.toStdString() + " is not built into the program");
    return QString::fromUtf8(file.readAll());
}

QString expandIncludes(const QString &name, int depth)
{
    if (depth > maxIncludeDepth)
        throw ShaderSourceError("shader includes nest too deep at " + name.toStdString());
    static const QRegularExpression include(QStringLiteral("^\\s*#include\\s+\"([^\"]+)\"\\s*$"));
    QString result;
    for (const QString &line : readShaderFile(name).split(QLatin1Char('\n'))) {
        const QRegularExpressionMatch match = include.match(line);
        result += match.hasMatch() ? expandIncludes(match.captured(1), depth + 1) : line + QLatin1Char('\n');
    }
    return result;
}

} // namespace

std::string glslVersionLine(int glslVersion)
{
    return "#version " + std::to_string(glslVersion) + " core\n";
}

const std::vector<int> &glslVersions()
{
    // The renderer's dialect first; 450 checks that a later GL takes it unchanged.
    static const std::vector<int> versions {tracerGlslVersion, 450};
    return versions;
}

std::string assembleShader(const std::string &name, const std::string &preamble, int glslVersion)
{
    return glslVersionLine(glslVersion) + preamble + expandIncludes(QString::fromStdString(name), 0).toStdString();
}

std::string tracerProgramDefines(const ShaderFeatures &features, FrameView view)
{
    return features.defines() + viewDefines(view);
}

TracerProgramSource tracerProgramSource(const std::string &defines, int glslVersion)
{
    return {assembleShader("fullscreen.vert", "", glslVersion), assembleShader("glsl.frag", defines, glslVersion)};
}

} // namespace rt
