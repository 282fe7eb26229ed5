// The one GL renderer of the ray tracer: shader program, scene buffers, texel buffer,
// full-screen pass and readback. Every context provider uses it unchanged: the
// RayWindow (Qt), and the headless EGL, OSMesa and Qt contexts of the command line.
//
// All calls need the renderer's GL context current on the calling thread; GL objects
// are created in the constructor / setScene and released in the destructor.
#pragma once

#include "context/GlProcResolver.h"
#include "hierarchy/SceneHierarchy.h"
#include "image/Image.h"
#include "scene/Effects.h"
#include "scene/FrameView.h"
#include "scene/Scene.h"
#include "shader/ShaderFeatures.h"

#include <glm/vec2.hpp>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rt {

class Framebuffer;

class RayRenderer {
public:
    explicit RayRenderer(const GlProcResolver &resolver);
    ~RayRenderer();
    RayRenderer(const RayRenderer &) = delete;
    RayRenderer &operator=(const RayRenderer &) = delete;

    // Compiles (or takes from the cache) the program for the scene's features, or for
    // every feature when specialize is false, and uploads scene, textures and skybox.
    // Throws GlError (with the compiler's log) or ShaderSourceError.
    void setScene(const Scene &scene, bool specialize = true);
    // The same with the effects given (featuresFor's, some switched off or on: the
    // window's effect toggles, the tests that force the hierarchy or the loops).
    void setScene(const Scene &scene, const ShaderFeatures &features);

    // What the frames show (scene/FrameView.h, docs/views.md): another view than Shaded
    // compiles its VIEW_* define in, and every frame then holds the view's raw data
    // (views/ViewColours makes a picture of it). Kept across setScene.
    void setView(FrameView view);
    FrameView view() const { return m_view; }

    // The effects switched off (scene/Effects.h): compiled out of the program
    // (shader/EffectMask), as for a scene that never called for them. Kept across setScene.
    void setEffects(const Effects &effects);
    const Effects &effects() const { return m_effects; }

    // Moves the viewpoint without re-uploading images: geometry is re-packed relative
    // to the new camera position.
    void setCamera(const Camera &camera);

    // A moving scene's next frame (motion/SceneAtTime): the spheres at the given
    // indices take the values of those in `spheres` (the scene's spheres, all of them,
    // at the new time), and only their entries of the sphere block are re-uploaded.
    // With the spheres in the bounding hierarchy (features().sphereHierarchy) the tree
    // is refitted to them instead and its nodes and spheres uploaded again.
    // The others, the materials, planes and images stay as uploaded; the program too
    // (which program a scene needs does not depend on where its spheres are).
    // Restarts the accumulation. Throws std::out_of_range for an index not in the scene
    // or a `spheres` of another size.
    void updateSpheres(const std::vector<int> &moved, const std::vector<Sphere> &spheres);

    // Traces the scene into the renderer's own float framebuffer at width x height
    // pixels and reads it back, top row first. Where llvmpipe's loop budget cut some
    // pixel's rays short (raytrace_shaders/loop_budget.glsl), the frame is traced again
    // with each pixel's samples split over more draws, summed by blending;
    // loopCutPixels() counts the pixels still cut.
    Image renderImage(int width, int height);

    // Progressive rendering (the window): each call traces one more pass at
    // renderWidth x renderHeight into a float accumulation buffer, then shows the running
    // mean of all passes so far, scaled to width x height, in framebuffer. Pass 0 is
    // exactly the image renderImage gives; later passes jitter the sub-pixel and
    // soft-shadow samples, so the mean converges to the anti-aliased picture.
    // Changing the scene, the camera or the render size restarts the accumulation.
    void drawProgressive(unsigned framebuffer, int width, int height, int renderWidth, int renderHeight);
    // Shows the mean of the passes so far again, without tracing another (a converged
    // window repainting its overlay). False when nothing is accumulated.
    bool showAccumulation(unsigned framebuffer, int width, int height);
    // The same for the columns from fromX to toX (fractions of the width) only: the
    // window's split comparison shows two renderers' images side by side.
    bool showAccumulation(unsigned framebuffer, int width, int height, double fromX, double toX);
    // The running mean itself, at the render size, top row first (empty before a pass):
    // the teaching views' data for views/ViewColours, and the accuracy panel's frames.
    Image accumulatedImage();
    void restartAccumulation() { m_passes = 0; }
    int accumulatedPasses() const { return m_passes; }
    // Pixels of the last frame or pass whose rays llvmpipe's loop budget cut short even
    // with one sample a draw: 0 unless the picture is incomplete.
    unsigned loopCutPixels() const { return m_loopCutPixels; }
    // The samples of a pixel that one draw traces: samples_per_pixel unless the loop
    // budget made tracePass split them.
    int samplesPerDraw() const
    {
        return m_samplesPerDraw > 0 ? std::min(m_samplesPerDraw, m_scene.render.samplesPerPixel)
                                    : m_scene.render.samplesPerPixel;
    }

    // How long the last setScene took, step by step (the load benchmark's figures:
    // raytrace --bench --mesh --load).
    struct SetupTimes {
        double programMs = 0.0; // choosing the program, and compiling it unless it is cached
        double hierarchyMs = 0.0; // building the bounding hierarchy (0 where it was kept)
        double imagesMs = 0.0; // packing and uploading textures and skybox (0 where unchanged)
        double packMs = 0.0; // packing the geometry relative to the camera
        double uploadMs = 0.0; // handing it to GL
        bool hierarchyKept = false; // the previous scene's tree served this one (sameShapes)
        bool buffersKept = false; // and its packed hierarchy buffers too (sameObjects, same camera)
    };
    const SetupTimes &lastSetupTimes() const { return m_setupTimes; }
    // How many bounding hierarchies setScene has built (refits do not count): a reload that
    // changed no object's shape builds none.
    int hierarchyBuilds() const { return m_hierarchyBuilds; }

    const ShaderFeatures &features() const { return m_features; }
    std::string glRenderer() const;
    std::string glVersion() const;
    std::size_t cachedProgramCount() const;

private:
    struct TracerProgram;
    // The GL objects, the programs and the render targets: defined in RayRenderer.cpp,
    // so that GL's headers stay out of this one (Qt's GUI code includes it).
    struct GlState;

    const TracerProgram &programFor(const ShaderFeatures &features);
    // Picks the program for the scene, the effects and the view (and the queue entries a
    // program of those features grew to before); throws what programFor throws.
    void setSceneAndProgram(const Scene &scene, bool specialize);
    void selectProgram();
    // Packs and uploads the scene relative to the camera; the hierarchy's buffers only where
    // they are not current (what is uploaded is what packing would give again).
    void uploadGeometry(bool hierarchyBuffersCurrent = false);
    void uploadImages();
    // What glsl.frag's counters say of a draw: pixels that wanted more queue entries than
    // the program has (the draw is then not the contract's image and must be traced
    // again), pixels whose loops llvmpipe's budget cut short, and the fewest queue
    // entries (a power of two) that held every pixel's queue.
    struct DrawCounts {
        unsigned queueOverflows = 0;
        unsigned loopCuts = 0;
        int queueEntriesFilled = 1;
    };
    // One pass of all of each pixel's samples, in draws of samplesPerDraw() samples,
    // blended into target (the renderer's own: its second colour attachment takes
    // glsl.frag's pixel_flags) with weight w: (1 - w) what is there + w the pass (w = 1:
    // the pass alone). Traced again while a draw wants more queue entries or the loop
    // budget cut a pixel short and the samples can be split further, then as pass 0 with
    // w = 1; returns whether that happened (what was accumulated before is gone).
    bool tracePass(const Framebuffer &target, int pass, float weight);
    // One full-screen draw of samples firstSample .. firstSample + sampleCount - 1 of
    // each pixel (each weighted 1 / samples_per_pixel), and what its pixel_flags say.
    DrawCounts drawPass(const Framebuffer &target, int pass, int firstSample, int sampleCount);
    bool queueCanGrow() const;
    // Doubles the compiled queue entries, up to the scene's queue_size (glsl.frag's QMAX).
    void growQueue();
    // Compiles (or takes from the cache) the program of these queue entries and keeps
    // them as what this feature set needs.
    void useQueueEntries(int entries);
    // After a feature set's first frame of queueLearningPixels or more (RayRenderer.cpp),
    // traced with the whole queue: keeps the entries that frame filled (at least
    // minimumQueueEntries) for the frames after it.
    void learnQueueEntries(int filled);
    // Before a pass: takes the program of the learned entries where they are fewer than
    // the program's. So the first frame costs one compilation, and the smaller program's
    // is paid by the frame after it.
    void adoptLearnedQueueEntries();

    std::unique_ptr<GlState> m_gl;
    // Queue entries a feature set needs, learned from its first frame and grown since, by
    // the defines setScene started it with.
    std::map<std::string, int> m_queueEntries;
    std::string m_startingDefines;
    const TracerProgram *m_program = nullptr;
    glm::ivec2 m_skyFaces {0, 0}; // PackedTextures::skyFaces
    bool m_imagesUploaded = false;
    std::size_t m_maxTexels = 0; // GL_MAX_TEXTURE_BUFFER_SIZE
    Scene m_scene;
    ShaderFeatures m_features;
    SceneHierarchy m_hierarchy; // built when m_features.hierarchy
    bool m_hierarchyBuilt = false; // m_hierarchy is the tree of m_scene's objects of m_hierarchyKinds
    ObjectKinds m_hierarchyKinds;
    int m_hierarchyBuilds = 0;
    SetupTimes m_setupTimes;
    FrameView m_view = FrameView::Shaded;
    Effects m_effects;
    bool m_specialize = true;
    std::optional<ShaderFeatures> m_forcedFeatures; // setScene's given effects, before the effect mask
    int m_passes = 0;
    int m_samplesPerDraw = 0; // draw's split of samples_per_pixel; 0: all in one draw
    unsigned m_loopCutPixels = 0;
};

} // namespace rt
