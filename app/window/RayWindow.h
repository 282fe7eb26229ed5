// RayWindow: the interactive ray tracer (design document, section 4.2.2).
//
// The scene is traced live by the one GL renderer (rt::RayRenderer) in a
// QOpenGLWindow. The document's functions keep their roles:
//   initializeGL  builds the renderer: shader program, scene buffers, skybox
//   paintGL       traces one progressive pass and draws the overlay
//   resizeGL      the new size restarts the accumulation
//   mousePress/Move/Release, wheel, key press/release and timerEvent steer the view
//   resizeEvent, moveEvent, hideEvent  follow the window (hiding leaves tracking and
//                 stops rendering)
//   setTrack      enters or leaves tracking: the captured cursor steers the view
//
// The class is written in three files by concern: RayWindow.cpp (GL, scene, mouse,
// motion), RayWindowKeys.cpp (the one key table, ui/KeyBindings, that also writes the
// F1 help) and RayWindowOverlay.cpp (what the info overlay says, section by section,
// laid out by ui/OverlayPainter). A new key is a row in bindKeys(); a new block of
// overlay text is a section in infoPanels(), the one list paintOverlay draws.
//
// Rendering is progressive and governed: while the view moves, frames are traced at
// the resolution the ResolutionGovernor says fits the frame-time budget; at rest
// passes accumulate at full resolution until convergedPasses, and then the window
// stops drawing until something changes. Device pixels go to the shader, logical
// pixels to the camera (a drag turns the view alike on any screen).
//
// A moving scene (spheres with a bounce) is animated: every frame places it at the
// AnimationClock's time and re-uploads only the moved spheres; Space pauses. While it
// runs the frames count as moving (governed resolution, no accumulation); paused, the
// picture converges as any still one.
//
// The user-facing description of every control is docs/ray-window.md.
#pragma once

#include "scene/Effects.h"
#include "scene/FrameView.h"
#include "scene/Scene.h"
#include "ui/KeyBindings.h"
#include "ui/OverlayPainter.h"
#include "views/ViewColours.h"
#include "window/AccuracyPanel.h"
#include "window/AnimationClock.h"
#include "window/BackgroundSceneLoader.h"
#include "window/OrbitCamera.h"
#include "window/RayTreePick.h"
#include "window/ResolutionGovernor.h"
#include "window/SceneBrowser.h"
#include "window/SceneWatcher.h"

#include <QBasicTimer>
#include <QElapsedTimer>
#include <QOpenGLWindow>
#include <QPointF>
#include <QSet>
#include <QString>
#include <QSurfaceFormat>

#include <memory>
#include <vector>

class QPainter;

namespace rt {

class RayRenderer;

// size scaled and rounded, at least one pixel each way: the traced size of a frame.
QSize scaledSize(const QSize &size, double scale);

class RayWindow : public QOpenGLWindow {
    Q_OBJECT
public:
    // Passes averaged before the picture counts as converged and drawing stops.
    static constexpr int convergedPasses = 32;
    // The view counts as moving until it has been still this long: a drag that pauses
    // between two mouse events must not flip to a full-resolution frame and back.
    static constexpr int restDelayMs = 100;
    // Period of the motion timer while keys are held or the zoom glides.
    static constexpr int motionTickMs = 16;

    // scene is already validated; scenePath is the file it came from (watched and
    // reloaded on save), empty for the built-in scene.
    RayWindow(const Scene &scene, const QString &scenePath);
    ~RayWindow() override;

    // The highest OpenGL core version of the tracer's (4.5, else 4.1: window/TracerFormat)
    // that the display gives, probed once; QPainter draws the overlay on the same context.
    static QSurfaceFormat requiredFormat();

    // The document's setTrack: tracking captures the cursor, hides it and lets its
    // motion orbit the view; leaving gives the cursor back.
    void setTrack(bool track);
    bool isTracking() const { return m_tracking; }

    // What the window shows, for the overlay, the title and tests.
    const OrbitCamera &orbitCamera() const { return m_camera; }
    const Scene &scene() const { return m_scene; }
    QString scenePath() const { return m_scenePath; }
    QString sceneName() const;
    QString errorText() const { return m_error; }
    // Whether a scene file is being read in the background right now.
    bool isLoadingScene() const { return m_loader.isLoading(); }
    int framesPainted() const { return m_framesPainted; }
    int accumulatedPasses() const;
    double renderScale() const { return m_renderScale; }
    double lastFrameMs() const { return m_lastFrameMs; }
    bool isMoving() const;
    const ResolutionGovernor &governor() const { return m_governor; }

    // A moving scene's clock (paused by Space); its time is that of the frame shown.
    const AnimationClock &animation() const { return m_animation; }
    bool isAnimated() const { return !m_movingSpheres.empty(); }
    // Jumps a moving scene to `seconds`, running or paused (tests, and a scrub to come).
    void setAnimationTime(double seconds);

    // The info overlay (scene, timing, shader); on by default, key I folds it away.
    void setOverlayVisible(bool visible);
    bool isOverlayVisible() const { return m_overlayVisible; }
    bool isHelpVisible() const { return m_helpVisible; }
    // The panels in the top-left corner, top to bottom, as paintOverlay draws them: the
    // info overlay's sections (none while I has folded it away or F1 shows the help)
    // and the accuracy panel (F2, shown with the info overlay folded too).
    QVector<OverlayPanel> infoPanels() const;
    // Their lines (translated), in order.
    QStringList infoLines() const;
    // What the last paint laid out in its overlays (panels and lines, with rectangles in
    // logical pixels): the text on screen, for tests.
    const OverlayLayout &drawnOverlay() const { return m_drawnOverlay; }
    QStringList helpLines() const { return m_keys.helpLines(); }
    const KeyBindings &keyBindings() const { return m_keys; }
    // Whether the picture has all its passes: paintGL then shows it without tracing.
    bool isConverged() const;

    // The teaching view shown (V steps through them) and the effects switched off
    // (F5-F8): docs/views.md. Both are the renderer's, kept across scenes.
    void setFrameView(FrameView view);
    FrameView frameView() const;
    const Effects &effects() const;
    // The heatmap's totals of the last frame drawn in that view.
    const HeatmapTotals &heatmapTotals() const { return m_heatmapTotals; }

    // The split comparison (key X, RayWindowSplit.cpp): the divider at a fraction of the
    // width, the document's Phong mode left of it, ray tracing right; below 0: off.
    void setSplit(double position);
    double splitPosition() const { return m_split; }

    // The live accuracy panel (key F2, RayWindowAccuracy.cpp): the quality settings the
    // keys step, the frame's time, rays per second and PSNR against the converged
    // reference of the view (window/AccuracyPanel.h).
    void setAccuracyVisible(bool visible);
    bool isAccuracyVisible() const { return m_accuracyVisible; }
    const AccuracyPanel &accuracyPanel() const { return m_accuracy; }
    // The settings shown: the scene's render settings and light samples, the resolution divisor.
    QualitySettings quality() const;
    void setQuality(const QualitySettings &quality);

    // The picked pixel's ray tree (key Y, then a click; RayWindowRayTree.cpp).
    const RayTreePick &rayTreePick() const { return m_rayTree; }

    // false: every shader effect compiled in, whatever the scene uses (--no-specialize,
    // the baseline the specialised shader is measured against; the same picture).
    // Applies to the scene shown and every scene after it.
    void setSpecialized(bool specialize);
    bool isSpecialized() const { return m_specialize; }

    // Where key P saves screenshots; the current folder by default.
    void setScreenshotFolder(const QString &folder) { m_screenshotFolder = folder; }

signals:
    void screenshotSaved(const QString &path);
    // Key C wrote the camera, settings and size to path (scene/KeptView.h).
    void viewKept(const QString &path);
    // Something was refused (a reload, a scene switch, a screenshot); message says why
    // and stays on screen until a scene is shown.
    void errorShown(const QString &message);
    void sceneShown(const QString &name);

protected:
    void initializeGL() override;
    void paintGL() override;
    void resizeGL(int w, int h) override;

    void mousePressEvent(QMouseEvent *ev) override;
    void mouseReleaseEvent(QMouseEvent *ev) override;
    void mouseMoveEvent(QMouseEvent *ev) override;
    void wheelEvent(QWheelEvent *ev) override;
    void resizeEvent(QResizeEvent *ev) override;
    void moveEvent(QMoveEvent *ev) override;
    void hideEvent(QHideEvent *ev) override;
    void focusOutEvent(QFocusEvent *ev) override;
    void keyPressEvent(QKeyEvent *ev) override;
    void keyReleaseEvent(QKeyEvent *ev) override;
    void timerEvent(QTimerEvent *ev) override;

private:
    void releaseGL();
    // Makes scene the one shown (compiling its program); on failure keeps the old one,
    // shows why and returns false.
    bool showScene(const Scene &scene, const QString &path, const QString &refusalContext);
    // Starts loading path on the loader's thread; the result is shown when it is read.
    void loadScene(const QString &path, const QString &refusalContext);
    void reloadScene(const QString &path);
    void stepScene(bool backwards);
    void stepSkybox(bool backwards);
    void changeQuality(QualitySettings (*step)(QualitySettings, int), int direction);
    void toggleShading();
    void resetView();
    void toggleFullScreen();
    void leaveOrQuit();

    void togglePause();
    void chooseMaterial(int choice);
    // Places the moving spheres at the clock's time (advanced by the wall time since the
    // last frame), re-uploading only them; nothing for a still scene.
    void advanceAnimation();

    void cameraChanged();
    void renderLater();
    void startMotion();
    void advanceMotion();
    glm::dvec3 flyDirection() const;
    void centreCursor();
    void showMessage(const QString &message);
    void showError(const QString &message);

    void bindKeys();

    // Teaching views and effect toggles (RayWindowViews.cpp).
    static QString viewName(FrameView view);
    void stepView();
    void toggleEffect(bool Effects::*effect, const char *name);
    // The view's picture over the traced frame (the renderer traced its raw data).
    void paintViewPicture();
    QStringList viewSection() const;
    void paintHeatmapLegend(QPainter &painter) const;

    void toggleSplit();
    void traceSplitPass(int renderWidth, int renderHeight);
    void showSplitPart();
    void paintSplitDivider();
    QStringList splitSection() const;
    // A press on the divider drags it (true: the event was the divider's).
    bool splitMousePress(QMouseEvent *ev);
    bool splitMouseMove(QMouseEvent *ev);
    bool splitMouseRelease(QMouseEvent *ev);

    // The accuracy panel (RayWindowAccuracy.cpp): the still frame's traced size, the
    // reference and measurements after each pass, the rays a frame traces (a heatmap
    // pass of a second renderer, once per settings and view) and the overlay's lines.
    QSize stillRenderSize() const;
    void measureAccuracy(bool timed);
    long long countFrameRays(int width, int height);
    QStringList accuracySection() const;

    // A pixel's ray tree (RayWindowRayTree.cpp): Y arms the pick (or hides the tree), the
    // click traces it, a new setting of the same scene traces it again, paintGL draws it.
    void toggleRayTreePick();
    void pickRayTree(const QPointF &position);
    void retraceRayTree(bool sameScene);
    void paintRayTree();

    void saveScreenshot();
    // Writes the kept view beside the screenshots; its path, or empty when it failed.
    QString keepView();
    void paintOverlay();
    // The info overlay's sections, top to bottom (RayWindowOverlay.cpp).
    QStringList gallerySection() const;
    QStringList frameSection() const;
    QStringList settingsSection() const;
    QStringList animationSection() const;
    void updateTitle();

    std::unique_ptr<RayRenderer> m_renderer;
    Scene m_scene; // the last good scene, its camera as in the file
    QString m_scenePath;
    SceneBrowser m_browser; // next/previous over the sample scenes
    KeyBindings m_keys; // every key, and the F1 help
    OrbitCamera m_camera;
    bool m_sceneChanged = true, m_cameraChanged = true;
    bool m_specialize = true;
    SceneWatcher m_watcher;
    BackgroundSceneLoader m_loader; // hot reloads and scene browsing, off the UI thread
    ResolutionGovernor m_governor;

    AnimationClock m_animation;
    QElapsedTimer m_animationWall; // wall time since the clock last advanced
    std::vector<int> m_movingSpheres; // motion::movingSpheres of m_scene
    double m_shownTime = 0.0; // the time the renderer's spheres are placed at

    bool m_tracking = false;
    QPointF m_trackCentre;
    bool m_leftDown = false, m_dragging = false;
    QPointF m_pressPos, m_lastDragPos;

    QSet<int> m_heldKeys;
    QBasicTimer m_motionTimer;
    QElapsedTimer m_motionClock;
    QElapsedTimer m_sinceCameraChange;

    bool m_overlayVisible = true, m_helpVisible = false;
    OverlayLayout m_drawnOverlay;
    QString m_error, m_message;
    bool m_glFailed = false; // no renderer could be made: nothing is traced
    QBasicTimer m_messageTimer;
    QString m_screenshotFolder;
    QString m_title;

    int m_framesPainted = 0;
    bool m_timeNextFrame = false; // false right after a new program: LLVM compiles on first draw
    double m_lastFrameMs = 0.0;
    double m_renderScale = 1.0;
    HeatmapTotals m_heatmapTotals;
    std::unique_ptr<RayRenderer> m_phongRenderer; // the split's Phong side
    bool m_phongStale = true; // the scene changed since the Phong side was set
    double m_split = -1.0;
    bool m_draggingSplit = false;
    QSize m_renderSize, m_deviceSize;
    bool m_accuracyVisible = false;
    AccuracyPanel m_accuracy;
    int m_resolutionDivisor = 1; // the panel's resolution: 1 full, 2 half, ...
    std::unique_ptr<RayRenderer> m_countRenderer; // the heatmap pass that counts a frame's rays
    long long m_raysPerFrame = 0;
    RayTreePick m_rayTree;
};

} // namespace rt
