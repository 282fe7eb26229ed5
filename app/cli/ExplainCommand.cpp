#include "cli/ExplainCommand.h"

#include "motion/SceneAtTime.h"
#include "raytree/RaySegments.h"
#include "raytree/RayTreePainter.h"
#include "raytree/RayTreeReport.h"
#include "reference/RayTreeRecorder.h"
#include "scene/BuiltinScene.h"
#include "scene/KeptView.h"
#include "scene/SceneLoader.h"

#include <QJsonDocument>

#include <iostream>

namespace rt {

int runExplain(const CliOptions &options)
{
    Scene scene;
    try {
        scene = loadSceneOrBuiltin(options.scenePath);
        if (!options.cameraPath.empty())
            scene.camera = loadKeptViewCamera(options.cameraPath);
    } catch (const SceneError &e) {
        std::cerr << "raytrace: " << e.what() << std::endl;
        return 2;
    }
    try {
        const Scene placed = motion::sceneAtTime(scene, options.time);
        const PickedPixel pixel = options.explainPixel.value_or(PickedPixel {});
        const reference::RayTree tree
            = reference::RayTreeTracer(placed, options.width, options.height).trace(pixel.x, pixel.y);
        if (options.json)
            std::cout << QJsonDocument(rayTreeJson(tree, placed)).toJson(QJsonDocument::Indented).toStdString();
        else
            std::cout << rayTreeTable(tree, placed);
        std::cout.flush();
        return 0;
    } catch (const std::exception &e) {
        std::cerr << "raytrace: " << e.what() << std::endl;
        return 1;
    }
}

Image withRayTree(const CliOptions &options, const Scene &placed, Image image)
{
    if (!options.rayTreePixel)
        return image;
    const reference::RayTree tree = reference::RayTreeTracer(placed, image.width, image.height)
                                        .trace(options.rayTreePixel->x, options.rayTreePixel->y);
    drawRayTreeOver(image, raySegments(tree, skyLengthFor(placed.camera)), placed.camera);
    return image;
}

} // namespace rt
