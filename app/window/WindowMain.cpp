#include "window/WindowMain.h"

#include "scene/BuiltinScene.h"
#include "scene/SceneLoader.h"
#include "ui/Translations.h"
#include "window/RayWindow.h"
#include "window/TracerFormat.h"

#include <QGuiApplication>

#include <iostream>

namespace rt {

int runWindow(const WindowOptions &options, int argc, char **argv)
{
    // Device pixels follow the screen's scale (HiDPI); fractional scales are kept, not
    // rounded, so a 1.5x screen gets a sharp 1.5x frame.
    QGuiApplication::setAttribute(Qt::AA_EnableHighDpiScaling);
    QGuiApplication::setHighDpiScaleFactorRoundingPolicy(Qt::HighDpiScaleFactorRoundingPolicy::PassThrough);
    QGuiApplication app(argc, argv);
    QGuiApplication::setApplicationName(QStringLiteral("raytrace"));
    const QString language = chooseUiLanguage(options.language);
    if (!installUiTranslation(language))
        std::cerr << "raytrace: the " << language.toStdString() << " translation is not built in; showing English"
                  << std::endl;

    Scene scene;
    try {
        scene = loadSceneOrBuiltin(options.scenePath);
    } catch (const SceneError &e) {
        std::cerr << "raytrace: " << e.what() << std::endl;
        return 2;
    }
    // Asked before the window opens: a window whose context fails can show nothing,
    // not even why.
    const TracerFormatChoice choice = chooseTracerFormat();
    if (!choice.refusal.isEmpty()) {
        std::cerr << "raytrace: " << choice.refusal.toStdString() << std::endl;
        return 1;
    }
    RayWindow window(scene, QString::fromStdString(options.scenePath));
    window.setSpecialized(options.specialize);
    window.resize(640, 480);
    window.show();
    return QGuiApplication::exec();
}

} // namespace rt
