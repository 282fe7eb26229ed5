#include "BounceWindow.h"

#include "Materials.h"

#include "glcore/Readback.h"

#include <QCursor>
#include <QFileInfo>
#include <QKeyEvent>
#include <QOpenGLContext>
#include <QSurfaceFormat>
#include <QTimerEvent>

#include <exception>

namespace rt::bounce {

namespace {

// About 60 timer calls a second; the physics takes whatever time really passed, so a
// late tick only makes that step longer.
constexpr int timerIntervalMs = 16;

QSurfaceFormat fixedFunctionFormat()
{
    QSurfaceFormat format;
    format.setRenderableType(QSurfaceFormat::OpenGL);
    format.setVersion(4, 5);
    format.setProfile(QSurfaceFormat::CompatibilityProfile);
    // Without this Qt under xcb hands out a core profile, where glBegin draws nothing.
    format.setOption(QSurfaceFormat::DeprecatedFunctions);
    format.setDepthBufferSize(24);
    format.setStencilBufferSize(8);
    return format;
}

} // namespace

BounceWindow::BounceWindow(const SceneOptions &options)
    : m_scene(options)
{
    setFormat(fixedFunctionFormat());
    updateTitle();
}

BounceWindow::~BounceWindow()
{
    releaseGl();
}

void BounceWindow::releaseGl()
{
    if (!m_gl)
        return;
    makeCurrent();
    m_scene.release();
    m_gl.reset();
    doneCurrent();
}

void BounceWindow::fail(const QString &message)
{
    m_timer.stop();
    releaseGl();
    emit failed(message);
}

void BounceWindow::initializeGL()
{
    // The textures belong to this context: free them while it still exists.
    connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &BounceWindow::releaseGl, Qt::UniqueConnection);
    QOpenGLContext *glContext = context();
    try {
        m_gl = std::make_unique<FixedFunctionGl>(
            [glContext](const char *name) { return reinterpret_cast<GlProc>(glContext->getProcAddress(name)); });
        if (glContext->format().stencilBufferSize() < 8)
            throw GlError("the window has no 8-bit stencil buffer to clip the reflection with");
        m_scene.init(*m_gl);
    } catch (const std::exception &e) {
        fail(QString::fromStdString(e.what()));
        return;
    }
    m_clock.start();
    m_timer.start(timerIntervalMs, Qt::PreciseTimer, this);
}

void BounceWindow::paintGL()
{
    if (!m_gl)
        return;
    const int width = static_cast<int>(this->width() * devicePixelRatio());
    const int height = static_cast<int>(this->height() * devicePixelRatio());
    try {
        m_scene.display(width, height);
        if (m_framesToCapture == 0) {
            m_capturedFrame = readColorBuffer(*m_gl, width, height);
            m_framesToCapture = -1;
            emit frameCaptured();
        } else if (m_framesToCapture > 0) {
            --m_framesToCapture;
        }
    } catch (const std::exception &e) {
        fail(QString::fromStdString(e.what()));
    }
}

void BounceWindow::requestFrameCapture(int framesToSkip)
{
    m_framesToCapture = framesToSkip;
    update();
}

void BounceWindow::keyPressEvent(QKeyEvent *event)
{
    // Time up to the key press first, so space pauses and resumes at this very moment.
    tick();
    const QPoint mouse = mapFromGlobal(QCursor::pos());
    const bool arrow = event->key() == Qt::Key_Left || event->key() == Qt::Key_Right || event->key() == Qt::Key_Up
        || event->key() == Qt::Key_Down;
    if (arrow) {
        // Holding an arrow keeps the light moving: auto-repeats count.
        const int key = event->key() == Qt::Key_Left ? GLUT_KEY_LEFT
            : event->key() == Qt::Key_Right          ? GLUT_KEY_RIGHT
            : event->key() == Qt::Key_Up             ? GLUT_KEY_UP
                                                     : GLUT_KEY_DOWN;
        m_scene.SpecialKeyFunc(key, mouse.x(), mouse.y());
    } else if (!event->isAutoRepeat() && event->text().size() == 1 && event->text().at(0).unicode() < 128) {
        // A held space must not toggle pause on and off.
        m_scene.KeyboardFunc(static_cast<unsigned char>(event->text().at(0).unicode()), mouse.x(), mouse.y());
    } else {
        QOpenGLWindow::keyPressEvent(event);
        return;
    }
    if (m_scene.quitRequested())
        close();
    updateTitle();
    update();
}

void BounceWindow::timerEvent(QTimerEvent *event)
{
    if (event->timerId() != m_timer.timerId()) {
        QOpenGLWindow::timerEvent(event);
        return;
    }
    tick();
    // QPaintDeviceWindow::update(): marks the window dirty and calls requestUpdate(),
    // which paints at the next frame the platform allows.
    update();
}

// The wall time since the last tick goes to the scene, paused or not: the scene drops
// it while paused, so resuming never hands the physics the paused interval.
void BounceWindow::tick()
{
    if (!m_clock.isValid()) // the clock starts with GL, when the scene starts moving
        return;
    const double elapsed = static_cast<double>(m_clock.nsecsElapsed()) * 1e-9;
    m_clock.restart();
    m_scene.TimerFunc(elapsed);
}

void BounceWindow::updateTitle()
{
    const QString sky = QFileInfo(QString::fromStdString(m_scene.skyboxFolder())).fileName();
    QString title = QStringLiteral("bounce_demo: %1").arg(QString::fromLatin1(materialNames[m_scene.material()]));
    if (!sky.isEmpty())
        title += QStringLiteral(", sky %1").arg(sky);
    if (m_scene.paused())
        title += QStringLiteral(" (paused)");
    setTitle(title);
}

} // namespace rt::bounce
