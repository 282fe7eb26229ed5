// mesh_bench: how long the GLSL tracer takes for a frame of a glass mesh over the
// showcase's floor, light and sky (scenes/default.json without its balls and box).
//
//   mesh_bench [--mesh torus|icosphere] [--material glass|mirror|red] [--size WxH] [--frames N]
//
// torus: 320 x 160 quads, 102 400 triangles, smooth; icosphere: 6 subdivisions, 81 920
// triangles, smooth. Prints the first frame (program, hierarchy and upload included) and
// the median of the warm ones, in ms, wall time around renderImage (which reads back).
#include "context/HeadlessContext.h"
#include "gl/RayRenderer.h"
#include "scene/SceneLoader.h"
#include "support/TestMeshes.h"

#include <QElapsedTimer>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

using namespace rt;

namespace {

int materialNamed(const Scene &scene, const std::string &name)
{
    for (std::size_t i = 0; i < scene.materials.size(); ++i) {
        if (scene.materials[i].name == name)
            return static_cast<int>(i);
    }
    throw std::runtime_error("scenes/default.json has no material " + name);
}

} // namespace

int main(int argc, char **argv)
{
    std::string meshName = "torus", materialName = "glass";
    int width = 640, height = 480, frames = 8;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string option = argv[i], value = argv[i + 1];
        if (option == "--mesh")
            meshName = value;
        else if (option == "--material")
            materialName = value;
        else if (option == "--size" && std::sscanf(value.c_str(), "%dx%d", &width, &height) == 2)
            continue;
        else if (option == "--frames")
            frames = std::max(2, std::stoi(value));
        else {
            std::fprintf(stderr,
                "usage: mesh_bench [--mesh torus|icosphere] [--material glass|mirror|red] "
                "[--size WxH] [--frames N]\n");
            return 2;
        }
    }
    try {
        Scene scene = loadSceneFile(RT_SOURCE_DIR "/scenes/default.json");
        scene.spheres.clear();
        scene.boxes.clear();
        const int material = materialNamed(scene, materialName);
        if (meshName == "torus") {
            constexpr int rings = 320, sides = 160;
            test::addMesh(scene, test::torus(1.0, 0.4, rings, sides), {0.0, 0.8, 0.0}, 1.0, material,
                test::torusNormals(rings, sides));
        } else {
            test::addMesh(scene, test::icosphere(6), {0.0, 0.8, 0.0}, 0.8, material, test::Normals::Smooth);
        }
        const std::unique_ptr<HeadlessContext> context = createHeadlessContext(Backend::Egl, GlProfile::Core45);
        RayRenderer renderer(context->resolver());
        QElapsedTimer timer;
        timer.start();
        renderer.setScene(scene);
        renderer.renderImage(width, height);
        const double first = static_cast<double>(timer.nsecsElapsed()) / 1e6;
        std::vector<double> warm;
        for (int f = 1; f < frames; ++f) {
            timer.restart();
            renderer.renderImage(width, height);
            warm.push_back(static_cast<double>(timer.nsecsElapsed()) / 1e6);
        }
        std::sort(warm.begin(), warm.end());
        std::string names;
        for (const std::string &name : renderer.features().names())
            names += (names.empty() ? "" : " ") + name;
        std::printf("%s of %zu triangles, %s, %dx%d on %s\nfeatures: %s\nfirst frame %.1f ms, warm median %.1f ms "
                    "(min %.1f, max %.1f, %zu frames)\n",
            meshName.c_str(), scene.triangles.size(), materialName.c_str(), width, height,
            renderer.glRenderer().c_str(), names.c_str(), first, warm[warm.size() / 2], warm.front(), warm.back(),
            warm.size());
    } catch (const std::exception &error) {
        std::fprintf(stderr, "mesh_bench: %s\n", error.what());
        return 1;
    }
    return 0;
}
