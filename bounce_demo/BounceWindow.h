// The bounce demo's window: Qt in the place of GLUT. Key presses go to the scene's
// KeyboardFunc / SpecialKeyFunc, a QBasicTimer calls its TimerFunc with the wall time
// measured by a QElapsedTimer, and paintGL() calls its display().
#pragma once

#include "BounceScene.h"
#include "FixedFunctionGl.h"

#include "image/Image.h"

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

    // Reads back the frame painted after `framesToSkip` more frames, from the window's
    // own back buffer before the swap, and emits frameCaptured().
    void requestFrameCapture(int framesToSkip = 0);
    const Image &capturedFrame() const { return m_capturedFrame; }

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
    void releaseGl();
    void tick();
    void updateTitle();
    void fail(const QString &message);

    BounceScene m_scene;
    std::unique_ptr<FixedFunctionGl> m_gl;
    QBasicTimer m_timer;
    QElapsedTimer m_clock;
    int m_framesToCapture = -1; // frames still to paint before the capture; -1: none asked
    Image m_capturedFrame;
};

} // namespace rt::bounce
