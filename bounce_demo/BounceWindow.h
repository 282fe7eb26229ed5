// The bounce demo's window: Qt in the place of GLUT. Key presses go to the scene's
// KeyboardFunc / SpecialKeyFunc through one key table (ui/KeyBindings, which also writes
// the F1 help), a QBasicTimer calls its TimerFunc with the wall time measured by a
// QElapsedTimer, and paintGL() calls its display() and then draws the overlay: the
// frame rate, and the help while F1 is on (ui/OverlayPainter, as the RayWindow's).
#pragma once

#include "BounceScene.h"
#include "FixedFunctionGl.h"

#include "image/Image.h"
#include "ui/FrameRateMeter.h"
#include "ui/KeyBindings.h"

#include <QBasicTimer>
#include <QElapsedTimer>
#include <QOpenGLWindow>

#include <memory>

namespace rt::bounce {

class BounceWindow : public QOpenGLWindow {
    Q_OBJECT
public:
    // Asks for what the scene needs: a compatibility profile with the deprecated
    // (fixed-function) functions, 24-bit depth and 8-bit stencil. Throws as
    // BounceScene's constructor does.
    explicit BounceWindow(const SceneOptions &options);
    ~BounceWindow() override;

    const BounceScene &scene() const { return m_scene; }

    // What a capture reads: the scene as display() drew it, or the frame as shown,
    // with the overlay over it.
    enum class Capture { Scene, WithOverlay };
    // Reads back the frame painted after `framesToSkip` more frames, from the window's
    // own back buffer before the swap, and emits frameCaptured().
    void requestFrameCapture(int framesToSkip = 0, Capture what = Capture::Scene);
    const Image &capturedFrame() const { return m_capturedFrame; }

    const KeyBindings &keyBindings() const { return m_keys; }
    bool isHelpVisible() const { return m_helpVisible; }
    // The overlay's text as drawn (translated): the frame-rate line, then the help.
    QStringList overlayLines() const;
    double framesPerSecond() const { return m_frameRate.framesPerSecond(); }

signals:
    void frameCaptured();
    // GL could not start or a frame could not be drawn; `message` says why.
    void failed(const QString &message);

protected:
    void initializeGL() override;
    void paintGL() override;
    void keyPressEvent(QKeyEvent *event) override;
    void timerEvent(QTimerEvent *event) override;

private:
    void bindKeys();
    void paintOverlay();
    void releaseGl();
    void tick();
    void updateTitle();
    void fail(const QString &message);

    BounceScene m_scene;
    std::unique_ptr<FixedFunctionGl> m_gl;
    QBasicTimer m_timer;
    QElapsedTimer m_clock;
    KeyBindings m_keys;
    bool m_helpVisible = false;
    FrameRateMeter m_frameRate;
    QElapsedTimer m_sinceStart; // the frame rate's clock
    int m_framesToCapture = -1; // frames still to paint before the capture; -1: none asked
    Capture m_captureWhat = Capture::Scene;
    Image m_capturedFrame;
};

} // namespace rt::bounce
