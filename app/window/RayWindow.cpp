#include "window/RayWindow.h"

#include "gl/RayRenderer.h"
#include "image/ImageFile.h"
#include "motion/SceneAtTime.h"
#include "scene/BuiltinScene.h"
#include "scene/KeptView.h"
#include "scene/RenderSettingRanges.h"
#include "scene/SceneLoader.h"
#include "skybox/SkyboxLoader.h"
#include "window/KeyMaterials.h"
#include "window/TracerFormat.h"

#include <QCursor>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QGuiApplication>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QPainter>
#include <QScreen>
#include <QStyleHints>
#include <QSurfaceFormat>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <iostream>

namespace rt {

namespace {

// How long a status message (screenshot saved, quality changed) stays on screen.
constexpr int messageMs = 3000;

bool sameCamera(const Camera &a, const Camera &b)
{
    return a.position == b.position && a.target == b.target && a.up == b.up && a.fovYDegrees == b.fovYDegrees;
}

// Paths are kept absolute, so that the watcher's path and the shown one compare equal.
QString absolutePath(const QString &path)
{
    return path.isEmpty() ? QString() : QFileInfo(path).absoluteFilePath();
}

// The files a scene read besides itself, for live reload: its meshes' OBJ files, named
// relative to the scene file's folder (docs/scene-format.md, "Meshes").
QStringList meshFiles(const Scene &scene, const QString &scenePath)
{
    QStringList files;
    if (scenePath.isEmpty())
        return files;
    const QDir folder = QFileInfo(scenePath).absoluteDir();
    for (const Mesh &mesh : scene.meshes)
        files.append(absolutePath(folder.absoluteFilePath(QString::fromStdString(mesh.file))));
    files.removeDuplicates();
    return files;
}

} // namespace

RayWindow::RayWindow(const Scene &scene, const QString &scenePath)
    : QOpenGLWindow(QOpenGLWindow::PartialUpdateBlit)
    , m_scene(scene)
    , m_scenePath(absolutePath(scenePath))
    , m_browser(QString::fromStdString(sampleSceneDir()))
    , m_keys("rt::RayWindow")
    , m_camera(scene.camera)
    , m_movingSpheres(motion::movingSpheres(scene))
{
    m_browser.setCurrent(m_scenePath);
    bindKeys();
    // PartialUpdateBlit: the frame lives in an FBO that outlasts the swap, so
    // grabFramebuffer() returns what was drawn, not an undefined back buffer.
    setFormat(requiredFormat());
    m_watcher.watch(m_scenePath, meshFiles(scene, m_scenePath));
    connect(&m_watcher, &SceneWatcher::sceneChanged, this, &RayWindow::reloadScene);
    connect(&m_loader, &BackgroundSceneLoader::loaded, this,
        [this](const QString &path, const Scene &scene, const QString &context) { showScene(scene, path, context); });
    connect(&m_loader, &BackgroundSceneLoader::refused, this,
        [this](const QString &, const QString &message, const QString &context) { showError(context + message); });
    updateTitle();
}

RayWindow::~RayWindow()
{
    releaseGL();
}

QSurfaceFormat RayWindow::requiredFormat()
{
    // Each probe is a throwaway context: once is enough, the display stays the same.
    static const QSurfaceFormat format = chooseTracerFormat().format;
    return format;
}

void RayWindow::releaseGL()
{
    if (!m_renderer)
        return;
    makeCurrent();
    m_phongRenderer.reset();
    m_countRenderer.reset();
    m_renderer.reset();
    doneCurrent();
}

QString RayWindow::sceneName() const
{
    return m_scenePath.isEmpty() ? tr("built-in scene") : QFileInfo(m_scenePath).fileName();
}

int RayWindow::accumulatedPasses() const
{
    return m_renderer ? m_renderer->accumulatedPasses() : 0;
}

void RayWindow::initializeGL()
{
    // The context goes when the platform window does (destroy(), a screen change): the
    // renderer's GL objects must go first, with it current.
    connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &RayWindow::releaseGL, Qt::UniqueConnection);
    QOpenGLContext *ctx = QOpenGLContext::currentContext();
    try {
        auto renderer = std::make_unique<RayRenderer>(
            [ctx](const char *n) { return reinterpret_cast<rt::GlProc>(ctx->getProcAddress(n)); });
        Scene shown = motion::sceneAtTime(m_scene, m_animation.time());
        shown.camera = m_camera.camera();
        renderer->setScene(shown, m_specialize);
        m_shownTime = m_animation.time();
        m_renderer = std::move(renderer);
    } catch (const std::exception &e) {
        m_glFailed = true;
        showError(tr("cannot trace in this window: %1").arg(QString::fromStdString(e.what())));
    }
    m_cameraChanged = false;
    m_timeNextFrame = false;
    updateTitle();
}

void RayWindow::resizeGL(int, int)
{
    // The device size, not the logical one Qt passes, is what the shader traces.
    m_governor.reset();
    if (m_renderer)
        m_renderer->restartAccumulation();
}

void RayWindow::paintGL()
{
    // Until X has unmapped a hidden window Qt still counts it as exposed and paints it:
    // nothing is traced then, and nothing more is asked for.
    if (!isVisible())
        return;
    QElapsedTimer frameClock;
    frameClock.start();
    QOpenGLFunctions *gl = context()->functions();
    m_deviceSize = size() * devicePixelRatio();
    if (!m_renderer) {
        gl->glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
        gl->glClear(GL_COLOR_BUFFER_BIT);
        paintOverlay();
        return;
    }
    // A converged picture is shown again as it is: a repaint for the overlay (a message,
    // a key that changes no view) must not trace pass 33, 34, ... of the same view.
    if (isConverged()) {
        try {
            m_renderer->showAccumulation(defaultFramebufferObject(), m_deviceSize.width(), m_deviceSize.height());
            showSplitPart();
            paintViewPicture();
            paintSplitDivider();
        } catch (const std::exception &e) {
            showError(QString::fromStdString(e.what()));
        }
        paintRayTree();
        paintOverlay();
        ++m_framesPainted;
        return;
    }
    const bool moving = isMoving();
    // Still frames are traced at the accuracy panel's resolution; moving ones at the
    // governor's, never finer than that.
    const double stillScale = 1.0 / m_resolutionDivisor;
    m_renderScale = moving ? std::min(m_governor.scale(), stillScale) : stillScale;
    m_renderSize = scaledSize(m_deviceSize, m_renderScale);
    try {
        advanceAnimation();
        if (m_cameraChanged) {
            m_renderer->setCamera(m_camera.camera());
            m_renderer->restartAccumulation();
            m_cameraChanged = false;
        }
        traceSplitPass(m_renderSize.width(), m_renderSize.height());
        m_renderer->drawProgressive(defaultFramebufferObject(), m_deviceSize.width(), m_deviceSize.height(),
            m_renderSize.width(), m_renderSize.height());
        showSplitPart();
        paintViewPicture();
        paintSplitDivider();
    } catch (const std::exception &e) {
        // Nothing more is requested: a failing draw must not become a busy loop of errors.
        showError(QString::fromStdString(e.what()));
        paintOverlay();
        return;
    }
    paintRayTree();
    paintOverlay();
    // The time of this frame is the time to finish it; without glFinish the tracer
    // would still be running when the clock stops.
    gl->glFinish();
    m_lastFrameMs = static_cast<double>(frameClock.nsecsElapsed()) / 1e6;
    if (m_timeNextFrame)
        m_governor.addFrame(m_lastFrameMs, m_renderScale);
    measureAccuracy(m_timeNextFrame);
    m_timeNextFrame = true;
    ++m_framesPainted;
    if (isMoving() || accumulatedPasses() < convergedPasses)
        renderLater();
}

// update(), not requestUpdate(): a QPaintDeviceWindow paints on an update request only
// when a region is dirty, and update() is what marks it.
void RayWindow::renderLater()
{
    update();
}

bool RayWindow::isConverged() const
{
    // A paused scene set to another time (setAnimationTime) has its spheres still to move.
    const bool spheresPlaced = !isAnimated() || m_animation.time() == m_shownTime;
    return m_renderer && !m_cameraChanged && !isMoving() && spheresPlaced && accumulatedPasses() >= convergedPasses
        && m_deviceSize == size() * devicePixelRatio() && m_renderSize == stillRenderSize();
}

bool RayWindow::isMoving() const
{
    return (isAnimated() && !m_animation.isPaused()) || flyDirection() != glm::dvec3(0.0) || m_camera.isZooming()
        || (m_sinceCameraChange.isValid() && m_sinceCameraChange.elapsed() < restDelayMs);
}

void RayWindow::cameraChanged()
{
    m_cameraChanged = true;
    m_sinceCameraChange.start();
    renderLater();
}

// ---- a moving scene ----------------------------------------------------------------

void RayWindow::advanceAnimation()
{
    if (!isAnimated())
        return;
    // The wall clock runs from the first frame on, and again from each resume.
    const double wallSeconds
        = m_animationWall.isValid() ? static_cast<double>(m_animationWall.nsecsElapsed()) / 1e9 : 0.0;
    m_animationWall.start();
    m_animation.advance(wallSeconds);
    if (m_animation.time() == m_shownTime)
        return;
    m_renderer->updateSpheres(m_movingSpheres, motion::spheresAtTime(m_scene, m_animation.time()));
    m_shownTime = m_animation.time();
}

void RayWindow::setAnimationTime(double seconds)
{
    m_animation.setTime(seconds);
    m_animationWall.invalidate();
    renderLater();
}

void RayWindow::togglePause()
{
    if (!isAnimated())
        return;
    // Paused where the last frame put it: the picture shown is the one that converges.
    // No message: the frame of a paused scene is the clean headless one (the info
    // overlay says "paused").
    m_animation.togglePause();
    m_animationWall.invalidate();
    renderLater();
}

void RayWindow::chooseMaterial(int choice)
{
    Scene changed = m_scene;
    if (!chooseKeyMaterial(changed, choice))
        return;
    if (showScene(changed, m_scenePath, QString()))
        showMessage(tr("material %1").arg(choice));
}

// ---- the scene ---------------------------------------------------------------------

bool RayWindow::showScene(const Scene &scene, const QString &anyPath, const QString &refusalContext)
{
    const QString path = absolutePath(anyPath);
    const bool newFileCamera = path != m_scenePath || !sameCamera(scene.camera, m_scene.camera);
    const OrbitCamera camera = newFileCamera ? OrbitCamera(scene.camera) : m_camera;
    // Another file starts at its time 0; a reload or a change of this one keeps the time.
    const AnimationClock animation = path != m_scenePath ? AnimationClock() : m_animation;
    if (m_renderer) {
        Scene shown = motion::sceneAtTime(scene, animation.time());
        shown.camera = camera.camera();
        makeCurrent();
        try {
            m_renderer->setScene(shown, m_specialize);
            m_renderer->restartAccumulation();
        } catch (const std::exception &e) {
            doneCurrent();
            showError(refusalContext + QString::fromStdString(e.what()));
            return false;
        }
        doneCurrent();
    }
    m_scene = scene;
    m_phongStale = true;
    m_camera = camera;
    m_cameraChanged = false;
    m_animation = animation;
    m_shownTime = animation.time();
    m_movingSpheres = motion::movingSpheres(scene);
    retraceRayTree(path == m_scenePath);
    m_scenePath = path;
    // A window without a renderer keeps saying why; a scene shown clears any other error.
    if (!m_glFailed)
        m_error.clear();
    m_governor.reset();
    m_timeNextFrame = false;
    // The same file again (a reload) keeps its watch, unless it now reads other meshes.
    if (const QStringList meshes = meshFiles(scene, path); m_watcher.path() != path || m_watcher.readFiles() != meshes)
        m_watcher.watch(path, meshes);
    updateTitle();
    renderLater();
    emit sceneShown(sceneName());
    return true;
}

void RayWindow::setSpecialized(bool specialize)
{
    if (specialize == m_specialize)
        return;
    m_specialize = specialize;
    // A renderer made already recompiles for the scene shown; before initializeGL the
    // first program is compiled this way.
    if (m_renderer)
        showScene(m_scene, m_scenePath, QString());
}

void RayWindow::loadScene(const QString &path, const QString &refusalContext)
{
    m_loader.load(path, refusalContext);
}

void RayWindow::reloadScene(const QString &path)
{
    // A refused save keeps the last good scene on screen, with the reason over it.
    loadScene(path, tr("reload refused, still showing the last good scene:") + QLatin1Char('\n'));
}

void RayWindow::stepScene(bool backwards)
{
    const QString next = m_browser.step(backwards ? -1 : +1);
    if (next.isEmpty()) {
        showError(tr("no scenes in %1").arg(m_browser.folder()));
        return;
    }
    loadScene(next, QString());
}

void RayWindow::stepSkybox(bool backwards)
{
    const int direction = backwards ? -1 : +1;
    const std::vector<std::string> names = bundledSkyboxNames();
    if (names.empty()) {
        showError(tr("no bundled skyboxes in %1").arg(QString::fromStdString(bundledSkyboxRoot())));
        return;
    }
    const int count = static_cast<int>(names.size());
    int current = -1;
    if (m_scene.skybox) {
        const QString shown = QFileInfo(QString::fromStdString(m_scene.skybox->folder)).canonicalFilePath();
        for (int i = 0; i < count; ++i) {
            const auto folder = findSkyboxFolder(names[static_cast<std::size_t>(i)], std::string());
            if (folder && QFileInfo(QString::fromStdString(*folder)).canonicalFilePath() == shown)
                current = i;
        }
    }
    const int next = current < 0 ? (direction > 0 ? 0 : count - 1) : (current + direction + count) % count;
    const std::string &name = names[static_cast<std::size_t>(next)];
    Scene changed = m_scene;
    try {
        // The scene format's own rule and budget for a "skybox" value.
        changed.skybox = loadSceneSkybox(name, m_scene.fileName, bundledSkyboxRoot());
    } catch (const SceneError &e) {
        showError(QString::fromStdString(e.what()));
        return;
    }
    if (showScene(changed, m_scenePath, QString()))
        showMessage(tr("skybox %1").arg(QString::fromStdString(name)));
}

void RayWindow::toggleShading()
{
    Scene changed = m_scene;
    const bool toPhong = changed.render.shading == Shading::RayTrace;
    changed.render.shading = toPhong ? Shading::Phong : Shading::RayTrace;
    if (showScene(changed, m_scenePath, QString()))
        showMessage(toPhong ? tr("Phong only") : tr("ray tracing"));
}

void RayWindow::resetView()
{
    m_camera = OrbitCamera(m_scene.camera);
    cameraChanged();
}

// ---- tracking, fullscreen, quitting -------------------------------------------------

void RayWindow::setTrack(bool track)
{
    if (track == m_tracking)
        return;
    m_tracking = track;
    m_leftDown = m_dragging = false;
    if (track) {
        // Each time tracking starts, motion counts from the window's centre.
        setCursor(Qt::BlankCursor);
        setMouseGrabEnabled(true);
        centreCursor();
    } else {
        setMouseGrabEnabled(false);
        unsetCursor();
    }
    renderLater();
}

void RayWindow::centreCursor()
{
    m_trackCentre = QPointF(QPoint(width() / 2, height() / 2)); // a whole pixel: the cursor sits on one
    QCursor::setPos(screen(), mapToGlobal(m_trackCentre.toPoint()));
}

void RayWindow::toggleFullScreen()
{
    if (windowStates() & Qt::WindowFullScreen)
        showNormal();
    else
        showFullScreen();
}

void RayWindow::leaveOrQuit()
{
    if (m_tracking)
        setTrack(false);
    else if (windowStates() & Qt::WindowFullScreen)
        showNormal();
    else
        close();
}

// ---- mouse --------------------------------------------------------------------------

void RayWindow::mousePressEvent(QMouseEvent *ev)
{
    if (splitMousePress(ev))
        return;
    if (m_rayTree.isArmed() && ev->button() == Qt::LeftButton && !m_tracking) {
        pickRayTree(ev->localPos());
        ev->accept();
        return;
    }
    if (ev->button() == Qt::RightButton) {
        toggleFullScreen();
    } else if (ev->button() == Qt::LeftButton) {
        if (m_tracking) {
            setTrack(false);
        } else {
            // Click or drag is decided by the motion that follows, before the release.
            m_leftDown = true;
            m_dragging = false;
            m_pressPos = m_lastDragPos = ev->localPos();
        }
    }
    ev->accept();
}

void RayWindow::mouseReleaseEvent(QMouseEvent *ev)
{
    if (splitMouseRelease(ev))
        return;
    if (ev->button() == Qt::LeftButton && m_leftDown) {
        const bool clicked = !m_dragging;
        m_leftDown = m_dragging = false;
        if (clicked)
            setTrack(true);
    }
    ev->accept();
}

void RayWindow::mouseMoveEvent(QMouseEvent *ev)
{
    if (splitMouseMove(ev))
        return;
    if (m_tracking) {
        const QPointF delta = ev->localPos() - m_trackCentre;
        // The cursor is put back at the centre after each motion: the warp's own event
        // arrives at the centre and moves nothing.
        if (delta.isNull())
            return;
        m_camera.orbitByPixels(delta.x(), delta.y());
        cameraChanged();
        centreCursor();
    } else if (m_leftDown && (ev->buttons() & Qt::LeftButton)) {
        const QPointF pos = ev->localPos();
        if (!m_dragging && (pos - m_pressPos).manhattanLength() >= QGuiApplication::styleHints()->startDragDistance())
            m_dragging = true; // the motion so far counts: m_lastDragPos is the press
        if (m_dragging) {
            const QPointF delta = pos - m_lastDragPos;
            m_lastDragPos = pos;
            m_camera.orbitByPixels(delta.x(), delta.y());
            cameraChanged();
        }
    }
    ev->accept();
}

void RayWindow::wheelEvent(QWheelEvent *ev)
{
    // One notch is 120; touchpads and smooth wheels send fractions of it.
    const double steps = ev->angleDelta().y() / 120.0;
    if (steps != 0.0) {
        m_camera.zoomBySteps(steps);
        startMotion();
        cameraChanged();
    }
    ev->accept();
}

// ---- the window ---------------------------------------------------------------------

void RayWindow::resizeEvent(QResizeEvent *ev)
{
    QOpenGLWindow::resizeEvent(ev);
    if (m_tracking)
        centreCursor();
    renderLater();
}

void RayWindow::moveEvent(QMoveEvent *ev)
{
    QOpenGLWindow::moveEvent(ev);
    // On another screen the device pixel ratio may differ: resizeGL is not called then.
    if (m_renderer && size() * devicePixelRatio() != m_deviceSize) {
        m_governor.reset();
        m_renderer->restartAccumulation();
    }
    if (m_tracking)
        centreCursor();
    renderLater();
}

void RayWindow::hideEvent(QHideEvent *ev)
{
    // Hidden, the window neither holds the mouse nor flies: no timer runs, and paintGL
    // traces nothing (see there) until it shows again.
    setTrack(false);
    m_heldKeys.clear();
    m_motionTimer.stop();
    m_leftDown = m_dragging = false;
    QOpenGLWindow::hideEvent(ev);
}

void RayWindow::focusOutEvent(QFocusEvent *ev)
{
    // A key released in another window never reaches this one: stop flying.
    if (!m_heldKeys.isEmpty()) {
        advanceMotion();
        m_heldKeys.clear();
    }
    QOpenGLWindow::focusOutEvent(ev);
}

// ---- motion -----------------------------------------------------------------------

void RayWindow::startMotion()
{
    if (m_motionTimer.isActive())
        return;
    m_motionClock.start();
    m_motionTimer.start(motionTickMs, Qt::PreciseTimer, this);
}

void RayWindow::advanceMotion()
{
    if (!m_motionTimer.isActive())
        return;
    const double seconds = static_cast<double>(m_motionClock.nsecsElapsed()) / 1e9;
    m_motionClock.start();
    const glm::dvec3 direction = flyDirection();
    const bool zooming = m_camera.isZooming();
    if (direction != glm::dvec3(0.0))
        m_camera.fly(direction, seconds);
    m_camera.advance(seconds);
    if (direction != glm::dvec3(0.0) || zooming)
        cameraChanged();
}

void RayWindow::timerEvent(QTimerEvent *ev)
{
    if (ev->timerId() == m_motionTimer.timerId()) {
        advanceMotion();
        if (m_heldKeys.isEmpty() && !m_camera.isZooming())
            m_motionTimer.stop();
    } else if (ev->timerId() == m_messageTimer.timerId()) {
        m_messageTimer.stop();
        m_message.clear();
        renderLater();
    } else {
        QOpenGLWindow::timerEvent(ev);
    }
}

// ---- screenshot, overlay, title -----------------------------------------------------

void RayWindow::saveScreenshot()
{
    if (!m_renderer)
        return;
    const QSize device = size() * devicePixelRatio();
    const QString folder = m_screenshotFolder.isEmpty() ? QDir::currentPath() : m_screenshotFolder;
    const QString stamp = QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss-zzz"));
    const QString base = m_scenePath.isEmpty() ? QStringLiteral("builtin") : QFileInfo(m_scenePath).completeBaseName();
    const QString path = QDir(folder).absoluteFilePath(QStringLiteral("raytrace-%1-%2.png").arg(base, stamp));
    // The traced frame at full precision and the window's device size, not a grab of
    // the screen (no overlay, no upscaling of a moving frame).
    Image image;
    makeCurrent();
    try {
        // The camera shown now, even if no frame has been painted since it moved: it is
        // the one the screenshot's metadata names.
        if (m_cameraChanged) {
            m_renderer->setCamera(m_camera.camera());
            m_cameraChanged = false;
        }
        image = m_renderer->renderImage(device.width(), device.height());
    } catch (const std::exception &e) {
        doneCurrent();
        showError(tr("screenshot failed: %1").arg(QString::fromStdString(e.what())));
        return;
    }
    doneCurrent();
    try {
        // The view travels with the picture (docs/cli.md, "Kept views"): --camera reads it.
        const QByteArray view = keptViewJson(
            m_camera.camera(), m_scene.render, device.width(), device.height(), m_scenePath.toStdString());
        writeImage(path.toStdString(), colourView(m_renderer->view(), image), {{keptViewKeyword, view.toStdString()}});
    } catch (const ImageError &e) {
        showError(tr("screenshot failed: %1").arg(QString::fromStdString(e.what())));
        return;
    }
    showMessage(tr("saved %1").arg(path));
    emit screenshotSaved(path);
}

QString RayWindow::keepView()
{
    const QSize device = size() * devicePixelRatio();
    const QString folder = m_screenshotFolder.isEmpty() ? QDir::currentPath() : m_screenshotFolder;
    const QString stamp = QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss-zzz"));
    const QString base = m_scenePath.isEmpty() ? QStringLiteral("builtin") : QFileInfo(m_scenePath).completeBaseName();
    QString path = QDir(folder).absoluteFilePath(QStringLiteral("raytrace-%1-%2.view.json").arg(base, stamp));
    QFile file(path);
    const QByteArray view
        = keptViewJson(m_camera.camera(), m_scene.render, device.width(), device.height(), m_scenePath.toStdString());
    if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate) || file.write(view) != view.size()) {
        showError(tr("keeping the view failed: %1: %2").arg(path, file.errorString()));
        return {};
    }
    showMessage(tr("view kept in %1 (raytrace --render SCENE --camera FILE)").arg(path));
    emit viewKept(path);
    return path;
}

void RayWindow::showMessage(const QString &message)
{
    m_message = message;
    m_messageTimer.start(messageMs, this);
    renderLater();
}

void RayWindow::showError(const QString &message)
{
    m_error = message;
    std::cerr << "raytrace: " << message.toStdString() << std::endl;
    emit errorShown(message);
    updateTitle();
    renderLater();
}

void RayWindow::updateTitle()
{
    const QString title = (m_error.isEmpty() ? tr("%1 - raytrace") : tr("%1 (error) - raytrace")).arg(sceneName());
    if (title != m_title) {
        m_title = title;
        setTitle(title);
    }
}

} // namespace rt
