#include "window/TracerFormat.h"

#include <QOpenGLContext>

namespace rt {

QSurfaceFormat tracerSurfaceFormat(GlVersion version)
{
    QSurfaceFormat format;
    format.setVersion(version.major, version.minor);
    format.setProfile(QSurfaceFormat::CoreProfile);
    return format;
}

TracerFormatChoice chooseTracerFormat()
{
    TracerFormatChoice choice {tracerSurfaceFormat(tracerContextVersions.front()), {}, {}};
    for (const GlVersion version : tracerContextVersions) {
        QOpenGLContext probe;
        probe.setFormat(tracerSurfaceFormat(version));
        if (!probe.create())
            continue;
        const GlVersion got {probe.format().majorVersion(), probe.format().minorVersion()};
        if (glVersionRefusal(got).empty())
            return {tracerSurfaceFormat(version), got, {}};
        if (choice.got < got)
            choice.got = got; // the best refused one, for the message
    }
    choice.refusal = QString::fromStdString(glVersionRefusal(choice.got));
    return choice;
}

} // namespace rt
