#include "gl/RayRenderer.h"

#include "gl/SceneBuffers.h"
#include "glcore/Framebuffer.h"
#include "glcore/GlObjects.h"
#include "glcore/GlProgram.h"
#include "glcore/GlVersion.h"
#include "glcore/Readback.h"
#include "scene/TracedTriangles.h"
#include "shader/EffectMask.h"
#include "shader/ShaderSource.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace rt {

namespace {

double millisecondsSince(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// The fewest pixels a frame needs for the renderer to learn from it the queue entries the
// view fills, and so compile a second, smaller program. A smaller queue saves 5-20 % of
// a frame (docs/performance.md) and its compilation costs 1-2 s on llvmpipe: at 320x240
// and more (the window's, the bench's frames) that is paid back within a few hundred
// frames; a smaller frame (the tests' 24x18 to 160x120) keeps the whole queue.
constexpr int queueLearningPixels = 320 * 240;

// The binding point of each of glsl.frag's uniform blocks, set on each program
// (scene_buffers.glsl names them in this order).
enum BlockBinding : GLuint { Materials, Spheres, Planes, Boxes, Lights, Textures, BlockCount };
constexpr std::array<const char *, BlockCount> blockNames {
    "Materials", "Spheres", "Planes", "Boxes", "Lights", "Textures"};
// glsl.frag's pixel_flags, one byte a pixel in the tracer's second render target.
constexpr unsigned flagQueueOverflowed = 1u;
constexpr unsigned flagLoopCut = 2u;
constexpr int flagQueuePeakShift = 2; // bit 2 + k: the queue held more than 2^k rays (k = 0 .. 5)
// hierarchy.glsl's buffers, each an integer buffer texture on texture unit
// firstHierarchyUnit + its number (unit 1 holds the texels).
enum HierarchyBinding : GLuint {
    HierarchyNodes,
    HierarchySpheres,
    HierarchyPlanes,
    HierarchyBoxes,
    HierarchyTriangles,
    HierarchyTriangleShading,
    HierarchyBufferCount
};
constexpr GLuint firstHierarchyUnit = 2;
constexpr std::array<const char *, HierarchyBufferCount> hierarchySamplerNames {"hierarchy_nodes", "hierarchy_spheres",
    "hierarchy_planes", "hierarchy_boxes", "hierarchy_triangles", "hierarchy_triangle_shading"};

// A uniform block holds exactly the capacity glsl.frag declares (the loader's limit),
// zero-padded: a bound range smaller than the block would be read past its end.
template<typename T>
void uploadBlock(
    const GlFunctions &gl, const GlBuffer &buffer, GLuint binding, const std::vector<T> &data, int capacity)
{
    std::vector<T> padded(static_cast<std::size_t>(capacity));
    std::copy_n(data.begin(), std::min(data.size(), padded.size()), padded.begin());
    gl.glBindBuffer(GL_UNIFORM_BUFFER, buffer.name());
    gl.glBufferData(
        GL_UNIFORM_BUFFER, static_cast<GLsizeiptr>(padded.size() * sizeof(T)), padded.data(), GL_STATIC_DRAW);
    gl.glBindBufferBase(GL_UNIFORM_BUFFER, binding, buffer.name());
}

// One of the hierarchy's buffers: exactly `data` (one zero element for none: a buffer
// texture needs some storage), seen by hierarchy.glsl as an RGBA32I buffer texture. Past
// the GL's buffer-texture limit the fetches would read zeros, a silently missing object.
template<typename T>
void uploadHierarchyBuffer(const GlFunctions &gl, const GlBuffer &buffer, const GlTexture &texture,
    const std::vector<T> &data, std::size_t maxTexels)
{
    static_assert(sizeof(T) % 16 == 0, "a whole number of RGBA32I texels");
    if (const std::size_t texels = data.size() * (sizeof(T) / 16); texels > maxTexels)
        throw GlError("the scene's bounding hierarchy needs a buffer of " + std::to_string(texels)
            + " texels; this GL's buffer textures hold at most " + std::to_string(maxTexels));
    const T none {};
    gl.glBindBuffer(GL_TEXTURE_BUFFER, buffer.name());
    gl.glBufferData(GL_TEXTURE_BUFFER, static_cast<GLsizeiptr>(std::max<std::size_t>(data.size(), 1) * sizeof(T)),
        data.empty() ? &none : data.data(), GL_STATIC_DRAW);
    gl.glBindTexture(GL_TEXTURE_BUFFER, texture.name());
    gl.glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32I, buffer.name());
}

// All textures' texels as one RGBA32F buffer texture (glsl.frag filters them itself).
void uploadTexels(
    const GlFunctions &gl, const GlBuffer &buffer, const GlTexture &texture, const std::vector<glm::vec4> &texels)
{
    const glm::vec4 none(0.0f); // a buffer texture needs some storage even with no textures
    gl.glBindBuffer(GL_TEXTURE_BUFFER, buffer.name());
    gl.glBufferData(GL_TEXTURE_BUFFER,
        static_cast<GLsizeiptr>(std::max<std::size_t>(texels.size(), 1) * sizeof(glm::vec4)),
        texels.empty() ? &none : texels.data(), GL_STATIC_DRAW);
    gl.glBindTexture(GL_TEXTURE_BUFFER, texture.name());
    gl.glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, buffer.name());
}

// Refuses a context below OpenGL 4.1 (glcore/GlVersion) with its one message, before the
// function table asks it for entry points it may not have.
const GlProcResolver &requireTracerGlVersion(const GlProcResolver &resolver)
{
    if (const std::string refusal = glVersionRefusal(currentGlVersion(resolver)); !refusal.empty())
        throw GlError(refusal);
    return resolver;
}

bool sameImage(const Image &a, const Image &b)
{
    return a.width == b.width && a.height == b.height && a.pixels == b.pixels;
}

// Whether two scenes have the same textures and skybox, texel for texel.
bool sameImages(const Scene &a, const Scene &b)
{
    if (a.textures.size() != b.textures.size() || a.skybox.has_value() != b.skybox.has_value())
        return false;
    for (std::size_t i = 0; i < a.textures.size(); ++i) {
        if (!sameImage(a.textures[i], b.textures[i]))
            return false;
    }
    if (a.skybox) {
        for (std::size_t f = 0; f < a.skybox->faces.size(); ++f) {
            if (!sameImage(a.skybox->faces[f], b.skybox->faces[f]))
                return false;
        }
    }
    return true;
}

// The tracer's target `target`, (re)made when it is missing or of another size: float
// colour, and glsl.frag's pixel_flags as an 8-bit integer second colour.
const Framebuffer &tracerTarget(const GlFunctions &gl, std::optional<Framebuffer> &target, int width, int height)
{
    if (!target || target->width() != width || target->height() != height) {
        target.reset(); // the old one goes before the new one is made
        target.emplace(gl, width, height, GL_RGBA32F, Framebuffer::DepthStencil::None, GL_R8UI);
    }
    return *target;
}

} // namespace

// A ray-tracing program and its uniforms' locations, looked up once when it is built.
struct RayRenderer::TracerProgram {
    explicit TracerProgram(GlProgram linked)
        : program(std::move(linked))
    {
        for (GLuint binding = 0; binding < BlockCount; ++binding)
            program.bindUniformBlock(blockNames[binding], binding);
    }

    GlProgram program;
    GLint imageSize = program.uniformLocation("image_size");
    GLint cameraRight = program.uniformLocation("camera_right");
    GLint cameraUp = program.uniformLocation("camera_up");
    GLint cameraForward = program.uniformLocation("camera_forward");
    GLint sphereCount = program.uniformLocation("sphere_count");
    GLint planeCount = program.uniformLocation("plane_count");
    GLint boxCount = program.uniformLocation("box_count");
    GLint lightCount = program.uniformLocation("light_count");
    GLint sceneAmbient = program.uniformLocation("scene_ambient");
    GLint maxDepth = program.uniformLocation("max_depth");
    GLint minPower = program.uniformLocation("min_power");
    GLint samplesPerPixel = program.uniformLocation("samples_per_pixel");
    GLint passIndex = program.uniformLocation("pass_index");
    GLint sampleFirst = program.uniformLocation("sample_first");
    GLint sampleCount = program.uniformLocation("sample_count");
    GLint queueSize = program.uniformLocation("queue_size");
    GLint skyFaces = program.uniformLocation("sky_faces");
    GLint texels = program.uniformLocation("texels");
    GLint hierarchyNodeCount = program.uniformLocation("hierarchy_node_count");
    std::array<GLint, HierarchyBufferCount> hierarchySamplers = samplerLocations();

private:
    std::array<GLint, HierarchyBufferCount> samplerLocations() const
    {
        std::array<GLint, HierarchyBufferCount> locations {};
        for (std::size_t i = 0; i < locations.size(); ++i)
            locations[i] = program.uniformLocation(hierarchySamplerNames[i]);
        return locations;
    }
};

struct RayRenderer::GlState {
    explicit GlState(const GlProcResolver &resolver)
        : gl(resolver)
    {
    }

    GlFunctions gl; // first: every object below is deleted through it
    GlVertexArray vertexArray {gl}; // empty: the full-screen triangle comes from gl_VertexID
    std::array<GlBuffer, BlockCount> blocks {
        GlBuffer(gl), GlBuffer(gl), GlBuffer(gl), GlBuffer(gl), GlBuffer(gl), GlBuffer(gl)}; // by BlockBinding
    std::array<GlBuffer, HierarchyBufferCount> hierarchy {
        GlBuffer(gl), GlBuffer(gl), GlBuffer(gl), GlBuffer(gl), GlBuffer(gl), GlBuffer(gl)}; // by HierarchyBinding
    std::array<GlTexture, HierarchyBufferCount> hierarchyTextures {GlTexture(gl), GlTexture(gl), GlTexture(gl),
        GlTexture(gl), GlTexture(gl), GlTexture(gl)}; // the buffer textures over them
    GlBuffer texels {gl}; // every texture's and the skybox's texels
    GlTexture texelTexture {gl}; // the buffer texture over texels
    std::map<std::string, TracerProgram> programs; // by the feature defines they were built with
    std::optional<Framebuffer> target; // renderImage's
    std::optional<Framebuffer> accumulation; // drawProgressive's running mean
};

RayRenderer::RayRenderer(const GlProcResolver &resolver)
    : m_gl(std::make_unique<GlState>(requireTracerGlVersion(resolver)))
{
    const GlFunctions &gl = m_gl->gl;
    GLint maxTexels = 0;
    gl.glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &maxTexels);
    m_maxTexels = static_cast<std::size_t>(std::max(maxTexels, 0));
    gl.check("creating the renderer's GL objects");
}

RayRenderer::~RayRenderer() = default;

std::size_t RayRenderer::cachedProgramCount() const
{
    return m_gl->programs.size();
}

std::string RayRenderer::glRenderer() const
{
    return reinterpret_cast<const char *>(m_gl->gl.glGetString(GL_RENDERER));
}

std::string RayRenderer::glVersion() const
{
    return reinterpret_cast<const char *>(m_gl->gl.glGetString(GL_VERSION));
}

const RayRenderer::TracerProgram &RayRenderer::programFor(const ShaderFeatures &features)
{
    const std::string defines = tracerProgramDefines(features, m_view);
    if (const auto found = m_gl->programs.find(defines); found != m_gl->programs.end())
        return found->second;
    const TracerProgramSource source = tracerProgramSource(defines);
    GlProgram program(m_gl->gl,
        {{GL_VERTEX_SHADER, source.vertex, "fullscreen.vert"}, {GL_FRAGMENT_SHADER, source.fragment, "glsl.frag"}},
        "the ray-tracing program");
    return m_gl->programs.try_emplace(defines, std::move(program)).first->second;
}

void RayRenderer::selectProgram()
{
    const ShaderFeatures chosen
        = m_forcedFeatures ? *m_forcedFeatures : (m_specialize ? featuresFor(m_scene) : allFeatures(m_scene));
    ShaderFeatures features = withEffects(chosen, m_effects);
    // A feature set traced before starts with the entries its frames have needed (the
    // bench and a reloaded scene set the same scene again and again); still no more than
    // this scene's queue_size.
    const std::string startingDefines = tracerProgramDefines(features, m_view);
    if (const auto learned = m_queueEntries.find(startingDefines); learned != m_queueEntries.end())
        features.queueSize = std::min(features.queueSize, learned->second);
    m_program = &programFor(features);
    m_features = features;
    m_startingDefines = startingDefines;
}

void RayRenderer::setScene(const Scene &scene, bool specialize)
{
    m_forcedFeatures.reset();
    setSceneAndProgram(scene, specialize);
}

void RayRenderer::setScene(const Scene &scene, const ShaderFeatures &features)
{
    m_forcedFeatures = features;
    setSceneAndProgram(scene, true);
}

void RayRenderer::setSceneAndProgram(const Scene &scene, bool specialize)
{
    // One buffer texture holds every texture and the skybox: past the GL's limit its
    // fetches would read zeros, a silently black sky.
    if (const std::size_t texels = packedTexelCount(scene); texels > m_maxTexels)
        throw GlError("the scene's textures and skybox have " + std::to_string(texels)
            + " texels; this GL's buffer textures hold at most " + std::to_string(m_maxTexels));
    // Packing and copying the texels (megabytes for a skybox) is skipped when they are
    // the ones already uploaded: the bench sets one scene's variants over and over.
    const bool imagesChanged = !m_imagesUploaded || !sameImages(scene, m_scene);
    Scene previous = std::move(m_scene);
    const bool previousSpecialize = m_specialize;
    m_scene = scene;
    m_specialize = specialize;
    m_samplesPerDraw = 0; // another scene's rays may need another split
    m_setupTimes = {};
    auto started = std::chrono::steady_clock::now();
    try {
        selectProgram();
    } catch (...) {
        m_scene = std::move(previous); // a program that does not compile keeps the old scene
        m_specialize = previousSpecialize;
        throw;
    }
    m_setupTimes.programMs = millisecondsSince(started);
    // Built once per scene in double precision (effects and views keep the kinds of
    // object it holds); packed again relative to the camera whenever it moves. A scene
    // whose objects have the shapes of the one before (a reload that edited a light or a
    // material) keeps its tree, and its buffers too where nothing packed in them changed.
    const ObjectKinds kinds {m_features.sphereHierarchy, m_features.planeHierarchy, m_features.boxHierarchy};
    const bool sameKinds = kinds.spheres == m_hierarchyKinds.spheres && kinds.planes == m_hierarchyKinds.planes
        && kinds.boxes == m_hierarchyKinds.boxes;
    const bool keepTree = m_features.hierarchy && m_hierarchyBuilt && sameKinds && sameShapes(previous, m_scene);
    const bool keepBuffers
        = keepTree && sameObjects(previous, m_scene) && previous.camera.position == m_scene.camera.position;
    started = std::chrono::steady_clock::now();
    if (keepTree) {
        m_hierarchy.triangles = TracedTriangleList(m_scene); // this scene's materials and object numbers
    } else if (m_features.hierarchy) {
        m_hierarchy = buildSceneHierarchy(m_scene, kinds);
        m_hierarchyKinds = kinds;
        ++m_hierarchyBuilds;
    } else {
        m_hierarchy = {};
    }
    m_hierarchyBuilt = m_features.hierarchy;
    m_setupTimes.hierarchyMs = millisecondsSince(started);
    m_setupTimes.hierarchyKept = keepTree;
    m_setupTimes.buffersKept = keepBuffers;
    previous = {}; // its images and triangles, where no longer shared, before the upload's own
    started = std::chrono::steady_clock::now();
    if (imagesChanged)
        uploadImages();
    m_imagesUploaded = true;
    m_setupTimes.imagesMs = millisecondsSince(started);
    uploadGeometry(keepBuffers);
    restartAccumulation();
}

void RayRenderer::setView(FrameView view)
{
    if (view == m_view)
        return;
    const FrameView previous = m_view;
    m_view = view;
    if (!m_program)
        return; // no scene yet: setScene builds the program with the view
    try {
        selectProgram();
    } catch (...) {
        m_view = previous; // keep the program that works
        throw;
    }
    restartAccumulation();
}

void RayRenderer::setEffects(const Effects &effects)
{
    if (effects == m_effects)
        return;
    const Effects previous = m_effects;
    m_effects = effects;
    if (!m_program)
        return; // no scene yet: setScene builds the program with the effects
    try {
        selectProgram();
    } catch (...) {
        m_effects = previous;
        throw;
    }
    restartAccumulation();
}

void RayRenderer::setCamera(const Camera &camera)
{
    m_scene.camera = camera;
    uploadGeometry();
    restartAccumulation();
}

void RayRenderer::updateSpheres(const std::vector<int> &moved, const std::vector<Sphere> &spheres)
{
    if (spheres.size() != m_scene.spheres.size())
        throw std::out_of_range("updateSpheres: the scene has " + std::to_string(m_scene.spheres.size())
            + " spheres, got " + std::to_string(spheres.size()));
    for (const int index : moved)
        m_scene.spheres.at(static_cast<std::size_t>(index)) = spheres.at(static_cast<std::size_t>(index));
    const GlFunctions &gl = m_gl->gl;
    if (m_features.sphereHierarchy) {
        // The spheres live in the hierarchy's buffers, in leaf order, and a moved one's
        // leaf and ancestors would no longer bound it: refit the tree (same leaves, new
        // bounds) and upload its nodes and spheres again (docs/performance.md).
        refitSceneHierarchy(m_hierarchy, m_scene);
        const PackedHierarchy hierarchy = packHierarchy(m_scene, m_hierarchy, m_scene.camera.position);
        uploadHierarchyBuffer(
            gl, m_gl->hierarchy[HierarchyNodes], m_gl->hierarchyTextures[HierarchyNodes], hierarchy.nodes, m_maxTexels);
        uploadHierarchyBuffer(gl, m_gl->hierarchy[HierarchySpheres], m_gl->hierarchyTextures[HierarchySpheres],
            hierarchy.spheres, m_maxTexels);
    } else {
        gl.glBindBuffer(GL_UNIFORM_BUFFER, m_gl->blocks[Spheres].name());
        for (const int index : moved) {
            // Relative to the camera, as uploadGeometry packs every sphere.
            const GpuSphere packed
                = packSphere(m_scene.spheres[static_cast<std::size_t>(index)], m_scene.camera.position);
            gl.glBufferSubData(GL_UNIFORM_BUFFER,
                static_cast<GLintptr>(static_cast<std::size_t>(index) * sizeof packed), sizeof packed, &packed);
        }
    }
    gl.check("uploading the moved spheres");
    restartAccumulation();
}

void RayRenderer::uploadGeometry(bool hierarchyBuffersCurrent)
{
    auto started = std::chrono::steady_clock::now();
    const PackedScene packed = packScene(m_scene, m_scene.camera.position,
        {!m_features.sphereHierarchy, !m_features.planeHierarchy, !m_features.boxHierarchy});
    const GlFunctions &gl = m_gl->gl;
    const auto &blocks = m_gl->blocks;
    if (m_features.hierarchy && !hierarchyBuffersCurrent) {
        const PackedHierarchy hierarchy = packHierarchy(m_scene, m_hierarchy, m_scene.camera.position);
        m_setupTimes.packMs = millisecondsSince(started);
        started = std::chrono::steady_clock::now();
        const auto upload = [&](HierarchyBinding binding, const auto &data) {
            uploadHierarchyBuffer(gl, m_gl->hierarchy[binding], m_gl->hierarchyTextures[binding], data, m_maxTexels);
        };
        upload(HierarchyNodes, hierarchy.nodes);
        upload(HierarchySpheres, hierarchy.spheres);
        upload(HierarchyPlanes, hierarchy.planes);
        upload(HierarchyBoxes, hierarchy.boxes);
        upload(HierarchyTriangles, hierarchy.triangles);
        upload(HierarchyTriangleShading, hierarchy.triangleShading);
    } else {
        m_setupTimes.packMs = millisecondsSince(started);
        started = std::chrono::steady_clock::now();
    }
    uploadBlock(gl, blocks[Materials], Materials, packed.materials, gpuCapacity::materials);
    uploadBlock(gl, blocks[Spheres], Spheres, packed.spheres, gpuCapacity::spheres);
    uploadBlock(gl, blocks[Planes], Planes, packed.planes, gpuCapacity::planes);
    uploadBlock(gl, blocks[Boxes], Boxes, packed.boxes, gpuCapacity::boxes);
    uploadBlock(gl, blocks[Lights], Lights, packed.lights, gpuCapacity::lights);
    gl.check("uploading the scene");
    m_setupTimes.uploadMs = millisecondsSince(started);
}

void RayRenderer::uploadImages()
{
    const GlFunctions &gl = m_gl->gl;
    // Textures and the skybox's faces live in one buffer texture and are filtered by
    // glsl.frag itself, with the weights and the face rule the CPU reference uses
    // (docs/tracing-conventions.md); llvmpipe's cube-map sampler cost more than the
    // four fetches (docs/performance.md).
    const PackedTextures packed = packTextures(m_scene);
    uploadBlock(gl, m_gl->blocks[Textures], Textures, packed.textures, gpuCapacity::textures);
    uploadTexels(gl, m_gl->texels, m_gl->texelTexture, packed.texels);
    m_skyFaces = packed.skyFaces;
    gl.check("uploading the textures and the skybox");
}

bool RayRenderer::tracePass(const Framebuffer &target, int pass, float weight)
{
    const int width = target.width(), height = target.height();
    const GlFunctions &gl = m_gl->gl;
    const int samples = m_scene.render.samplesPerPixel;
    adoptLearnedQueueEntries();
    bool startedOver = false;
    for (;;) {
        const int perDraw = samplesPerDraw();
        DrawCounts counts;
        gl.glBlendColor(0.0f, 0.0f, 0.0f, weight);
        for (int first = 0; first < samples && counts.queueOverflows == 0; first += perDraw) {
            // The first draw mixes the pass into what is there; each later one adds its
            // samples (every draw's are already weighted 1 / samples_per_pixel).
            if (first == 0 && weight == 1.0f) {
                gl.glDisable(GL_BLEND);
            } else {
                gl.glEnable(GL_BLEND);
                gl.glBlendFunc(GL_CONSTANT_ALPHA, first == 0 ? GL_ONE_MINUS_CONSTANT_ALPHA : GL_ONE);
            }
            const DrawCounts drawn = drawPass(target, pass, first, std::min(perDraw, samples - first));
            counts.queueOverflows += drawn.queueOverflows;
            counts.loopCuts += drawn.loopCuts;
            counts.queueEntriesFilled = std::max(counts.queueEntriesFilled, drawn.queueEntriesFilled);
        }
        gl.glDisable(GL_BLEND);
        if (counts.queueOverflows > 0) {
            growQueue();
        } else if (counts.loopCuts > 0 && perDraw > 1) {
            m_samplesPerDraw = (perDraw + 1) / 2;
        } else {
            m_loopCutPixels = counts.loopCuts;
            if (width * height >= queueLearningPixels)
                learnQueueEntries(counts.queueEntriesFilled);
            return startedOver;
        }
        // What was blended in is not the contract's image: overwrite it, as pass 0.
        startedOver = true;
        weight = 1.0f;
        pass = 0;
    }
}

bool RayRenderer::queueCanGrow() const
{
    return m_features.transport && !m_features.phongShading && m_features.queueSize < m_scene.render.queueSize;
}

void RayRenderer::growQueue()
{
    useQueueEntries(std::min(2 * m_features.queueSize, m_scene.render.queueSize));
}

void RayRenderer::useQueueEntries(int entries)
{
    ShaderFeatures resized = m_features;
    resized.queueSize = entries;
    m_program = &programFor(resized);
    m_features = resized;
    m_queueEntries[m_startingDefines] = entries;
}

void RayRenderer::learnQueueEntries(int filled)
{
    // Only the first frame of a feature set is traced with the whole queue, so only its
    // count is what the view fills; after it the entries only grow. The normals, depth
    // and id views trace no queue (their counts are 0): a smaller queue there would be
    // a second program for the same picture.
    const bool tracesTheQueue = m_features.transport && !m_features.phongShading
        && (m_view == FrameView::Shaded || m_view == FrameView::Heatmap);
    if (!tracesTheQueue || m_features.queueSize <= 1 || m_queueEntries.count(m_startingDefines) > 0)
        return;
    m_queueEntries[m_startingDefines] = std::min(m_features.queueSize, std::max(filled, minimumQueueEntries));
}

void RayRenderer::adoptLearnedQueueEntries()
{
    const auto learned = m_queueEntries.find(m_startingDefines);
    if (learned != m_queueEntries.end() && learned->second < m_features.queueSize)
        useQueueEntries(learned->second);
}

RayRenderer::DrawCounts RayRenderer::drawPass(const Framebuffer &target, int pass, int firstSample, int sampleCount)
{
    const GlFunctions &gl = m_gl->gl;
    const TracerProgram &program = *m_program;
    const int width = target.width(), height = target.height();
    gl.glBindFramebuffer(GL_FRAMEBUFFER, target.name());
    gl.glViewport(0, 0, width, height);
    gl.glUseProgram(program.program.name());
    const CameraFrame frame = cameraFrame(m_scene.camera, static_cast<double>(width) / height);
    gl.glUniform2f(program.imageSize, static_cast<float>(width), static_cast<float>(height));
    gl.glUniform3f(program.cameraRight, frame.right.x, frame.right.y, frame.right.z);
    gl.glUniform3f(program.cameraUp, frame.up.x, frame.up.y, frame.up.z);
    gl.glUniform3f(program.cameraForward, frame.forward.x, frame.forward.y, frame.forward.z);
    gl.glUniform1i(program.sphereCount, static_cast<int>(m_scene.spheres.size()));
    gl.glUniform1i(program.planeCount, static_cast<int>(m_scene.planes.size()));
    gl.glUniform1i(program.boxCount, axisAlignedBoxCount(m_scene)); // the others are triangles
    gl.glUniform1i(program.lightCount, static_cast<int>(m_scene.lights.size()));
    const glm::vec3 ambient(m_scene.ambient);
    gl.glUniform3f(program.sceneAmbient, ambient.x, ambient.y, ambient.z);
    gl.glUniform1i(program.maxDepth, m_scene.render.maxDepth);
    gl.glUniform1f(program.minPower, static_cast<float>(m_scene.render.minPower));
    gl.glUniform1i(program.samplesPerPixel, m_scene.render.samplesPerPixel);
    gl.glUniform1i(program.passIndex, pass);
    gl.glUniform1i(program.sampleFirst, firstSample);
    gl.glUniform1i(program.sampleCount, sampleCount);
    gl.glUniform1i(program.queueSize, m_scene.render.queueSize);
    gl.glUniform2i(program.skyFaces, m_skyFaces.x, m_skyFaces.y);
    for (GLuint binding = 0; binding < BlockCount; ++binding)
        gl.glBindBufferBase(GL_UNIFORM_BUFFER, binding, m_gl->blocks[binding].name());
    if (m_features.hierarchy) {
        for (GLuint binding = 0; binding < HierarchyBufferCount; ++binding) {
            gl.glActiveTexture(GL_TEXTURE0 + firstHierarchyUnit + binding);
            gl.glBindTexture(GL_TEXTURE_BUFFER, m_gl->hierarchyTextures[binding].name());
            gl.glUniform1i(program.hierarchySamplers[binding], static_cast<GLint>(firstHierarchyUnit + binding));
        }
        gl.glUniform1i(program.hierarchyNodeCount, static_cast<int>(m_hierarchy.nodes.size()));
    }
    gl.glActiveTexture(GL_TEXTURE1);
    gl.glBindTexture(GL_TEXTURE_BUFFER, m_gl->texelTexture.name());
    gl.glUniform1i(program.texels, 1);
    gl.glActiveTexture(GL_TEXTURE0);
    gl.glBindVertexArray(m_gl->vertexArray.name());
    gl.glDrawArrays(GL_TRIANGLES, 0, 3);
    gl.check("drawing the ray-traced frame");
    unsigned overflows = 0, loopCuts = 0, peaks = 0;
    for (const unsigned char flags : readSecondByteBuffer(gl, width, height)) {
        overflows += (flags & flagQueueOverflowed) != 0 ? 1 : 0;
        loopCuts += (flags & flagLoopCut) != 0 ? 1 : 0;
        peaks |= static_cast<unsigned>(flags) >> flagQueuePeakShift;
    }
    // The fewest entries, a power of two, that held every pixel's queue: 2^k where no
    // pixel held more than 2^k rays (peak bit k clear everywhere); 64, the most a scene
    // has, where some pixel held more than 32.
    int filled = 64;
    for (int k = 5; k >= 0 && (peaks & (1u << k)) == 0; --k)
        filled = 1 << k;
    // With the queue at the scene's queue_size an overflow is the contract's own (the
    // ray is dropped, as the reference drops it), not a reason to trace again.
    return {queueCanGrow() ? overflows : 0, loopCuts, filled};
}

Image RayRenderer::renderImage(int width, int height)
{
    const Framebuffer &target = tracerTarget(m_gl->gl, m_gl->target, width, height);
    tracePass(target, 0, 1.0f);
    return readColorBuffer(m_gl->gl, width, height);
}

void RayRenderer::drawProgressive(unsigned framebuffer, int width, int height, int renderWidth, int renderHeight)
{
    const GlFunctions &gl = m_gl->gl;
    const std::optional<Framebuffer> &previous = m_gl->accumulation;
    if (!previous || previous->width() != renderWidth || previous->height() != renderHeight)
        m_passes = 0;
    const Framebuffer &accumulation = tracerTarget(gl, m_gl->accumulation, renderWidth, renderHeight);
    // Running mean by blending: mean_k = mean_(k-1) (1 - w) + pass_k w with w = 1/(k+1);
    // pass 0 (w = 1) overwrites whatever was there.
    if (tracePass(accumulation, m_passes, 1.0f / static_cast<float>(m_passes + 1)))
        m_passes = 0; // traced again with a larger queue or split samples: the mean starts over
    ++m_passes;
    showAccumulation(framebuffer, width, height);
}

bool RayRenderer::showAccumulation(unsigned framebuffer, int width, int height)
{
    return showAccumulation(framebuffer, width, height, 0.0, 1.0);
}

bool RayRenderer::showAccumulation(unsigned framebuffer, int width, int height, double fromX, double toX)
{
    const std::optional<Framebuffer> &accumulation = m_gl->accumulation;
    if (!accumulation || m_passes == 0)
        return false;
    // Scaled (bilinear) when the internal resolution is below the window's.
    const GlFunctions &gl = m_gl->gl;
    const int renderWidth = accumulation->width(), renderHeight = accumulation->height();
    const auto column = [](double fraction, int size) { return static_cast<int>(std::lround(fraction * size)); };
    gl.glBindFramebuffer(GL_READ_FRAMEBUFFER, accumulation->name());
    gl.glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
    gl.glBlitFramebuffer(column(fromX, renderWidth), 0, column(toX, renderWidth), renderHeight, column(fromX, width), 0,
        column(toX, width), height, GL_COLOR_BUFFER_BIT,
        renderWidth == width && renderHeight == height ? GL_NEAREST : GL_LINEAR);
    gl.glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    gl.check("showing the accumulated frame");
    return true;
}

Image RayRenderer::accumulatedImage()
{
    const std::optional<Framebuffer> &accumulation = m_gl->accumulation;
    if (!accumulation || m_passes == 0)
        return {};
    const GlFunctions &gl = m_gl->gl;
    gl.glBindFramebuffer(GL_READ_FRAMEBUFFER, accumulation->name());
    Image image = readColorBuffer(gl, accumulation->width(), accumulation->height());
    gl.glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    return image;
}

} // namespace rt
