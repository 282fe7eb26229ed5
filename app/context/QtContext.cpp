#include "context/QtContext.h"

#include "glcore/GlVersion.h"

#include <QGuiApplication>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QSurfaceFormat>

namespace rt {

namespace {

// Why Qt cannot open its default platform here, or empty when it can. On Linux and the
// other X11 systems that platform is xcb (or wayland), and Qt aborts the program when it
// finds no display; Windows and macOS always have theirs.
QString missingDisplay()
{
#if defined(Q_OS_UNIX) && !defined(Q_OS_MACOS)
    const QString platform = qEnvironmentVariable("QT_QPA_PLATFORM");
    const bool needsDisplay = platform.isEmpty() || platform.startsWith(QLatin1String("xcb"))
        || platform.startsWith(QLatin1String("wayland"));
    if (needsDisplay && qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY"))
        return QStringLiteral("no display (DISPLAY is not set); Qt's OpenGL contexts need X here (run under Xvfb)");
#endif
    return {};
}

QSurfaceFormat formatFor(GlVersion version, GlProfile profile)
{
    QSurfaceFormat format;
    format.setVersion(version.major, version.minor);
    if (profile == GlProfile::Core) {
        format.setProfile(QSurfaceFormat::CoreProfile);
    } else {
        // Without DeprecatedFunctions xcb gives a core context for a compatibility request.
        format.setProfile(QSurfaceFormat::CompatibilityProfile);
        format.setOption(QSurfaceFormat::DeprecatedFunctions);
    }
    return format;
}

// The QGuiApplication's argc and argv must outlive it.
int applicationArgc = 1;
char applicationName[] = "raytrace";
char *applicationArgv[] = {applicationName, nullptr};

} // namespace

QtContext::QtContext(GlProfile profile)
{
    if (!QCoreApplication::instance()) {
        if (const QString why = missingDisplay(); !why.isEmpty())
            throw GlContextError("Qt: " + why.toStdString());
        m_application = std::make_unique<QGuiApplication>(applicationArgc, applicationArgv);
    } else if (!qobject_cast<QGuiApplication *>(QCoreApplication::instance())) {
        throw GlContextError("Qt: the program runs a QCoreApplication; Qt's OpenGL contexts need a QGuiApplication");
    }
    GlVersion best;
    for (const GlVersion version : tracerContextVersions) {
        auto context = std::make_unique<QOpenGLContext>();
        context->setFormat(formatFor(version, profile));
        if (!context->create())
            continue;
        const GlVersion got {context->format().majorVersion(), context->format().minorVersion()};
        if (glVersionRefusal(got).empty()) {
            m_context = std::move(context);
            break;
        }
        if (best < got)
            best = got;
    }
    if (!m_context) {
        const QString platform = QGuiApplication::platformName();
        if (best.major == 0)
            throw GlContextError("Qt: the \"" + platform.toStdString()
                + "\" platform makes no OpenGL context (Qt's contexts need a display here: xcb under X or Xvfb)");
        throw GlContextError("Qt: " + glVersionRefusal(best));
    }
    m_surface = std::make_unique<QOffscreenSurface>();
    m_surface->setFormat(m_context->format());
    m_surface->create();
    if (!m_surface->isValid())
        throw GlContextError("Qt: cannot create an offscreen surface on the \""
            + QGuiApplication::platformName().toStdString() + "\" platform");
    makeCurrent();
}

// The members go in reverse order: the context, its surface, then the application.
QtContext::~QtContext()
{
    m_context->doneCurrent();
}

void QtContext::makeCurrent()
{
    if (!m_context->makeCurrent(m_surface.get()))
        throw GlContextError("Qt: cannot make the context current");
}

void QtContext::doneCurrent()
{
    m_context->doneCurrent();
}

GlProcResolver QtContext::resolver() const
{
    QOpenGLContext *context = m_context.get();
    return [context](const char *name) { return reinterpret_cast<GlProc>(context->getProcAddress(name)); };
}

} // namespace rt
