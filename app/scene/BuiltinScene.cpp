#include "scene/BuiltinScene.h"

#include "program/DataDirectory.h"
#include "scene/SceneLoader.h"

#include <QFile>

#include <cstdlib>

static void registerSceneResources()
{
    Q_INIT_RESOURCE(scenes);
}

namespace rt {

std::string sampleSceneDir()
{
    if (const char *overrideDir = std::getenv("RAYTRACE_SCENE_DIR"); overrideDir && *overrideDir)
        return overrideDir;
    return dataDirectory() + "/scenes";
}

Scene loadBuiltinScene()
{
    registerSceneResources();
    QFile file(QStringLiteral(":/scenes/default.json"));
    if (!file.open(QIODevice::ReadOnly))
        throw SceneError("(built-in scene)", "", "is not compiled into the program");
    // Its skybox is bundled and its textures sit beside the sample scenes.
    return parseScene(file.readAll(), "(built-in scene)", sampleSceneDir());
}

Scene loadSceneOrBuiltin(const std::string &path)
{
    return path.empty() ? loadBuiltinScene() : loadSceneFile(path);
}

} // namespace rt
