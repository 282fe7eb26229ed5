#include "gl/RayRenderer.h"

#include "gl/GlFunctions.h"
#include "gl/GlProgram.h"
#include "gl/SceneBuffers.h"
#include "shader/ShaderSource.h"

#include <algorithm>
#include <vector>

namespace rt {

namespace {

enum BufferBinding { Materials, Spheres, Planes, Boxes, Lights, Textures, Texels, QueueOverflows, BufferCount };

// A uniform block holds exactly the capacity glsl.frag declares (the loader's limit),
// zero-padded: a bound range smaller than the block would be read past its end.
template<typename T>
void uploadBlock(const GlFunctions &gl, GLuint buffer, GLuint binding, const std::vector<T> &data, int capacity)
{
    std::vector<T> padded(static_cast<std::size_t>(capacity));
    std::copy_n(data.begin(), std::min(data.size(), padded.size()), padded.begin());
    gl.BindBuffer(GL_UNIFORM_BUFFER, buffer);
    gl.BufferData(GL_UNIFORM_BUFFER, static_cast<GLsizeiptr>(padded.size() * sizeof(T)), padded.data(), GL_STATIC_DRAW);
    gl.BindBufferBase(GL_UNIFORM_BUFFER, binding, buffer);
}

// All textures' texels as one RGBA32F buffer texture (glsl.frag filters them itself).
void uploadTexels(const GlFunctions &gl, GLuint buffer, GLuint texture, const std::vector<glm::vec4> &texels)
{
    const glm::vec4 none(0.0f); // a buffer texture needs some storage even with no textures
    gl.BindBuffer(GL_TEXTURE_BUFFER, buffer);
    gl.BufferData(GL_TEXTURE_BUFFER,
        static_cast<GLsizeiptr>(std::max<std::size_t>(texels.size(), 1) * sizeof(glm::vec4)),
        texels.empty() ? &none : texels.data(), GL_STATIC_DRAW);
    gl.BindTexture(GL_TEXTURE_BUFFER, texture);
    gl.TexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, buffer);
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

} // namespace

RayRenderer::RayRenderer(const GlProcResolver &resolver)
    : m_gl(std::make_unique<GlFunctions>(resolver))
{
    m_gl->GenVertexArrays(1, &m_vertexArray);
    m_gl->GenBuffers(BufferCount, m_buffers);
    m_gl->GenTextures(1, &m_texelTexture);
    GLint maxTexels = 0;
    m_gl->GetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &maxTexels);
    m_maxTexels = static_cast<std::size_t>(std::max(maxTexels, 0));
    m_gl->check("creating the renderer's GL objects");
}

RayRenderer::~RayRenderer()
{
    for (const auto &entry : m_programs)
        m_gl->DeleteProgram(entry.second);
    m_gl->DeleteBuffers(BufferCount, m_buffers);
    m_gl->DeleteTextures(1, &m_texelTexture);
    m_gl->DeleteVertexArrays(1, &m_vertexArray);
    for (unsigned framebuffer : {m_targetFramebuffer, m_accumulationFramebuffer})
        if (framebuffer)
            m_gl->DeleteFramebuffers(1, &framebuffer);
    for (unsigned texture : {m_targetTexture, m_accumulationTexture})
        if (texture)
            m_gl->DeleteTextures(1, &texture);
}

std::string RayRenderer::glRenderer() const
{
    return reinterpret_cast<const char *>(m_gl->GetString(GL_RENDERER));
}

std::string RayRenderer::glVersion() const
{
    return reinterpret_cast<const char *>(m_gl->GetString(GL_VERSION));
}

unsigned RayRenderer::programFor(const ShaderFeatures &features)
{
    const std::string defines = features.defines();
    if (const auto found = m_programs.find(defines); found != m_programs.end())
        return found->second;
    const GLuint program = buildProgram(*m_gl,
        {{GL_VERTEX_SHADER, assembleShader("fullscreen.vert", ""), "fullscreen.vert"},
            {GL_FRAGMENT_SHADER, assembleShader("glsl.frag", defines), "glsl.frag"}},
        "the ray-tracing program");
    m_programs.emplace(defines, program);
    return program;
}

void RayRenderer::setScene(const Scene &scene, bool specialize)
{
    ShaderFeatures features = specialize ? featuresFor(scene) : allFeatures(scene);
    // A feature set whose queue grew before starts where it grew to (the bench and a
    // reloaded scene set the same scene again and again); still no more than this
    // scene's queue_size.
    const std::string startingDefines = features.defines();
    if (const auto grown = m_grownQueueEntries.find(startingDefines); grown != m_grownQueueEntries.end())
        features.queueSize = std::max(features.queueSize, std::min(grown->second, scene.render.queueSize));
    // One buffer texture holds every texture and the skybox: past the GL's limit its
    // fetches would read zeros, a silently black sky.
    if (const std::size_t texels = packedTexelCount(scene); texels > m_maxTexels)
        throw GlError("the scene's textures and skybox have " + std::to_string(texels)
            + " texels; this GL's buffer textures hold at most " + std::to_string(m_maxTexels));
    const unsigned program = programFor(features); // may throw: keep the old scene then
    // Packing and copying the texels (megabytes for a skybox) is skipped when they are
    // the ones already uploaded: the bench sets one scene's variants over and over.
    const bool imagesChanged = !m_imagesUploaded || !sameImages(scene, m_scene);
    m_scene = scene;
    m_features = features;
    m_startingDefines = startingDefines;
    m_program = program;
    if (imagesChanged)
        uploadImages();
    m_imagesUploaded = true;
    uploadGeometry();
    restartAccumulation();
}

void RayRenderer::setCamera(const Camera &camera)
{
    m_scene.camera = camera;
    uploadGeometry();
    restartAccumulation();
}

void RayRenderer::uploadGeometry()
{
    const PackedScene packed = packScene(m_scene, m_scene.camera.position);
    const GlFunctions &gl = *m_gl;
    uploadBlock(gl, m_buffers[Materials], Materials, packed.materials, gpuCapacity::materials);
    uploadBlock(gl, m_buffers[Spheres], Spheres, packed.spheres, gpuCapacity::spheres);
    uploadBlock(gl, m_buffers[Planes], Planes, packed.planes, gpuCapacity::planes);
    uploadBlock(gl, m_buffers[Boxes], Boxes, packed.boxes, gpuCapacity::boxes);
    uploadBlock(gl, m_buffers[Lights], Lights, packed.lights, gpuCapacity::lights);
    gl.check("uploading the scene");
}

void RayRenderer::uploadImages()
{
    const GlFunctions &gl = *m_gl;
    // Textures and the skybox's faces live in one buffer texture and are filtered by
    // glsl.frag itself, with the weights and the face rule the CPU reference uses
    // (docs/tracing-conventions.md); llvmpipe's cube-map sampler cost more than the
    // four fetches (docs/performance.md).
    const PackedTextures packed = packTextures(m_scene);
    uploadBlock(gl, m_buffers[Textures], Textures, packed.textures, gpuCapacity::textures);
    uploadTexels(gl, m_buffers[Texels], m_texelTexture, packed.texels);
    m_skyFaces = packed.skyFaces;
    gl.check("uploading the textures and the skybox");
}

void RayRenderer::draw(unsigned framebuffer, int width, int height)
{
    while (drawPass(framebuffer, width, height, 0))
        growQueue();
}

bool RayRenderer::queueCanGrow() const
{
    return m_features.transport && !m_features.phongShading && m_features.queueSize < m_scene.render.queueSize;
}

void RayRenderer::growQueue()
{
    ShaderFeatures grown = m_features;
    grown.queueSize = std::min(2 * m_features.queueSize, m_scene.render.queueSize);
    m_program = programFor(grown);
    m_features = grown;
    m_grownQueueEntries[m_startingDefines] = grown.queueSize;
}

bool RayRenderer::drawPass(unsigned framebuffer, int width, int height, int pass)
{
    const GlFunctions &gl = *m_gl;
    gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    gl.Viewport(0, 0, width, height);
    gl.UseProgram(m_program);
    const CameraFrame frame = cameraFrame(m_scene.camera, static_cast<double>(width) / height);
    auto location = [&](const char *name) { return gl.GetUniformLocation(m_program, name); };
    gl.Uniform2f(location("image_size"), static_cast<float>(width), static_cast<float>(height));
    gl.Uniform3f(location("camera_right"), frame.right.x, frame.right.y, frame.right.z);
    gl.Uniform3f(location("camera_up"), frame.up.x, frame.up.y, frame.up.z);
    gl.Uniform3f(location("camera_forward"), frame.forward.x, frame.forward.y, frame.forward.z);
    gl.Uniform1i(location("sphere_count"), static_cast<int>(m_scene.spheres.size()));
    gl.Uniform1i(location("plane_count"), static_cast<int>(m_scene.planes.size()));
    gl.Uniform1i(location("box_count"), static_cast<int>(m_scene.boxes.size()));
    gl.Uniform1i(location("light_count"), static_cast<int>(m_scene.lights.size()));
    const glm::vec3 ambient(m_scene.ambient);
    gl.Uniform3f(location("scene_ambient"), ambient.x, ambient.y, ambient.z);
    gl.Uniform1i(location("max_depth"), m_scene.render.maxDepth);
    gl.Uniform1f(location("min_power"), static_cast<float>(m_scene.render.minPower));
    gl.Uniform1i(location("samples_per_pixel"), m_scene.render.samplesPerPixel);
    gl.Uniform1i(location("pass_index"), pass);
    gl.Uniform1i(location("queue_size"), m_scene.render.queueSize);
    const GLuint noOverflows = 0;
    gl.BindBuffer(GL_ATOMIC_COUNTER_BUFFER, m_buffers[QueueOverflows]);
    gl.BufferData(GL_ATOMIC_COUNTER_BUFFER, sizeof noOverflows, &noOverflows, GL_DYNAMIC_READ);
    gl.BindBufferBase(GL_ATOMIC_COUNTER_BUFFER, 0, m_buffers[QueueOverflows]);
    gl.Uniform2i(location("sky_faces"), m_skyFaces.x, m_skyFaces.y);
    for (GLuint binding = 0; binding < Texels; ++binding)
        gl.BindBufferBase(GL_UNIFORM_BUFFER, binding, m_buffers[binding]);
    gl.ActiveTexture(GL_TEXTURE1);
    gl.BindTexture(GL_TEXTURE_BUFFER, m_texelTexture);
    gl.Uniform1i(location("texels"), 1);
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindVertexArray(m_vertexArray);
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
    gl.check("drawing the ray-traced frame");
    if (!queueCanGrow())
        return false; // the queue has all the scene's entries: nothing can overflow
    GLuint overflows = 0;
    gl.MemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    gl.BindBuffer(GL_ATOMIC_COUNTER_BUFFER, m_buffers[QueueOverflows]);
    gl.GetBufferSubData(GL_ATOMIC_COUNTER_BUFFER, 0, sizeof overflows, &overflows);
    gl.check("reading the queue's overflow count");
    return overflows > 0;
}

void RayRenderer::ensureFloatTarget(FloatTarget target, int width, int height)
{
    if (target.framebuffer && target.width == width && target.height == height)
        return;
    const GlFunctions &gl = *m_gl;
    if (!target.framebuffer) {
        gl.GenFramebuffers(1, &target.framebuffer);
        gl.GenTextures(1, &target.texture);
    }
    gl.BindTexture(GL_TEXTURE_2D, target.texture);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, width, height, 0, GL_RGBA, GL_FLOAT, nullptr);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.BindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, target.texture, 0);
    if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw GlError(
            "the float framebuffer of " + std::to_string(width) + "x" + std::to_string(height) + " is not complete");
    gl.check("creating the float framebuffer");
    target.width = width;
    target.height = height;
}

Image RayRenderer::renderImage(int width, int height)
{
    ensureFloatTarget({m_targetFramebuffer, m_targetTexture, m_targetWidth, m_targetHeight}, width, height);
    draw(m_targetFramebuffer, width, height);
    const GlFunctions &gl = *m_gl;
    std::vector<float> rgba(static_cast<std::size_t>(width) * height * 4);
    gl.ReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, rgba.data());
    gl.check("reading the frame back");
    // GL's rows count from the bottom; images are stored top row first.
    Image image(width, height);
    for (int y = 0; y < height; ++y) {
        const float *row = &rgba[static_cast<std::size_t>(height - 1 - y) * width * 4];
        for (int x = 0; x < width; ++x)
            image.set(x, y, {row[x * 4], row[x * 4 + 1], row[x * 4 + 2]});
    }
    return image;
}

void RayRenderer::drawProgressive(unsigned framebuffer, int width, int height, int renderWidth, int renderHeight)
{
    const GlFunctions &gl = *m_gl;
    if (m_accumulationWidth != renderWidth || m_accumulationHeight != renderHeight)
        m_passes = 0;
    ensureFloatTarget({m_accumulationFramebuffer, m_accumulationTexture, m_accumulationWidth, m_accumulationHeight},
        renderWidth, renderHeight);
    // Running mean by blending: mean_k = mean_(k-1) (1 - w) + pass_k w with w = 1/(k+1);
    // pass 0 (w = 1) overwrites whatever was there.
    const float weight = 1.0f / static_cast<float>(m_passes + 1);
    gl.Enable(GL_BLEND);
    gl.BlendColor(0.0f, 0.0f, 0.0f, weight);
    gl.BlendFunc(GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA);
    while (drawPass(m_accumulationFramebuffer, renderWidth, renderHeight, m_passes)) {
        // The pass is already blended in: start the mean again with the larger queue.
        growQueue();
        m_passes = 0;
        gl.BlendColor(0.0f, 0.0f, 0.0f, 1.0f);
    }
    gl.Disable(GL_BLEND);
    ++m_passes;
    // Show it, scaled (bilinear) when the internal resolution is below the window's.
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, m_accumulationFramebuffer);
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
    gl.BlitFramebuffer(0, 0, renderWidth, renderHeight, 0, 0, width, height, GL_COLOR_BUFFER_BIT,
        renderWidth == width && renderHeight == height ? GL_NEAREST : GL_LINEAR);
    gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    gl.check("showing the accumulated frame");
}

} // namespace rt
