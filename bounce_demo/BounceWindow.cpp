#include "BounceWindow.h"

#include "Materials.h"

#include "glcore/Readback.h"
#include "ui/OverlayPainter.h"

#include <QCursor>
#include <QFileInfo>
#include <QKeyEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QPainter>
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
    , m_keys("rt::bounce::BounceWindow")
{
    setFormat(fixedFunctionFormat());
    bindKeys();
    updateTitle();
}

// The table, in the order F1 lists it. Each row hands the scene the GLUT character or
// special key of the document's KeyboardFunc / SpecialKeyFunc; rows match Qt's key(),
// not the typed text, so Caps Lock (an upper-case S) changes nothing.
void BounceWindow::bindKeys()
{
    const auto keyboard = [this](unsigned char key) {
        return [this, key](const KeyBindings::KeyPress &) {
            const QPoint mouse = mapFromGlobal(QCursor::pos());
            m_scene.KeyboardFunc(key, mouse.x(), mouse.y());
        };
    };
    const auto special = [this](int key) {
        return [this, key](const KeyBindings::KeyPress &) {
            const QPoint mouse = mapFromGlobal(QCursor::pos());
            m_scene.SpecialKeyFunc(key, mouse.x(), mouse.y());
        };
    };
    m_keys.addPress({Qt::Key_Space}, QT_TRANSLATE_NOOP("rt::bounce::BounceWindow", "Space"),
        QT_TRANSLATE_NOOP("rt::bounce::BounceWindow", "pause / resume"), keyboard(' '));
    m_keys.addPress({Qt::Key_1, Qt::Key_2, Qt::Key_3, Qt::Key_4, Qt::Key_5},
        QT_TRANSLATE_NOOP("rt::bounce::BounceWindow", "1 - 5"),
        QT_TRANSLATE_NOOP("rt::bounce::BounceWindow", "material: chrome, brass, bronze, obsidian, cyan-magenta-yellow"),
        [keyboard](const KeyBindings::KeyPress &press) {
            keyboard(static_cast<unsigned char>('1' + (press.key - Qt::Key_1)))(press);
        });
    // Holding an arrow keeps the light moving: auto-repeats count.
    m_keys.addRepeating({Qt::Key_Left}, QT_TRANSLATE_NOOP("rt::bounce::BounceWindow", "Left"),
        QT_TRANSLATE_NOOP("rt::bounce::BounceWindow", "light around the ball, one way"), special(GLUT_KEY_LEFT));
    m_keys.addRepeating({Qt::Key_Right}, QT_TRANSLATE_NOOP("rt::bounce::BounceWindow", "Right"),
        QT_TRANSLATE_NOOP("rt::bounce::BounceWindow", "light around the ball, the other way"), special(GLUT_KEY_RIGHT));
    m_keys.addPress({Qt::Key_S}, QT_TRANSLATE_NOOP("rt::bounce::BounceWindow", "S"),
        QT_TRANSLATE_NOOP("rt::bounce::BounceWindow", "next skybox"), keyboard('s'));
    m_keys.addPress({Qt::Key_E}, QT_TRANSLATE_NOOP("rt::bounce::BounceWindow", "E"),
        QT_TRANSLATE_NOOP("rt::bounce::BounceWindow", "endless bouncing on / off"), keyboard('e'));
    m_keys.addPress({Qt::Key_R}, QT_TRANSLATE_NOOP("rt::bounce::BounceWindow", "R"),
        QT_TRANSLATE_NOOP("rt::bounce::BounceWindow", "drop the ball again"), keyboard('r'));
    m_keys.addPress({Qt::Key_F1}, QT_TRANSLATE_NOOP("rt::bounce::BounceWindow", "F1"),
        QT_TRANSLATE_NOOP("rt::bounce::BounceWindow", "this help"),
        [this](const KeyBindings::KeyPress &) { m_helpVisible = !m_helpVisible; });
    m_keys.addPress({Qt::Key_Escape}, QT_TRANSLATE_NOOP("rt::bounce::BounceWindow", "Esc"),
        QT_TRANSLATE_NOOP("rt::bounce::BounceWindow", "quit"), keyboard(27));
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
    m_sinceStart.start();
    m_timer.start(timerIntervalMs, Qt::PreciseTimer, this);
}

void BounceWindow::paintGL()
{
    if (!m_gl)
        return;
    const int width = static_cast<int>(this->width() * devicePixelRatio());
    const int height = static_cast<int>(this->height() * devicePixelRatio());
    try {
        m_frameRate.addFrame(static_cast<double>(m_sinceStart.nsecsElapsed()) * 1e-9);
        m_scene.display(width, height);
        const bool capture = m_framesToCapture == 0;
        if (capture && m_captureWhat == Capture::Scene)
            m_capturedFrame = readColorBuffer(*m_gl, width, height);
        paintOverlay();
        if (capture && m_captureWhat == Capture::WithOverlay)
            m_capturedFrame = readColorBuffer(*m_gl, width, height);
        if (capture) {
            m_framesToCapture = -1;
            emit frameCaptured();
        } else if (m_framesToCapture > 0) {
            --m_framesToCapture;
        }
    } catch (const std::exception &e) {
        fail(QString::fromStdString(e.what()));
    }
}

QStringList BounceWindow::overlayLines() const
{
    QStringList lines {tr("%1 frames/s   F1 help").arg(m_frameRate.framesPerSecond(), 0, 'f', 0)};
    if (m_helpVisible)
        lines << m_keys.helpLines();
    return lines;
}

void BounceWindow::paintOverlay()
{
    // The glyph cache uploads rows padded to 4 bytes.
    QOpenGLFunctions *gl = context()->functions();
    gl->glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    {
        QPainter painter(this);
        OverlayPainter overlay(painter, QRect(QPoint(0, 0), size()).adjusted(8, 8, -8, -8));
        const QStringList lines = overlayLines();
        overlay.addTop({lines.mid(0, 1)});
        overlay.addTop({lines.mid(1)});
    }
    // QPainter draws with shaders and buffers of its own; the fixed-function scene
    // needs no program bound (display() sets the rest of its state each frame).
    gl->glUseProgram(0);
    gl->glBindBuffer(GL_ARRAY_BUFFER, 0);
    gl->glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    gl->glActiveTexture(GL_TEXTURE0);
}

void BounceWindow::requestFrameCapture(int framesToSkip, Capture what)
{
    m_framesToCapture = framesToSkip;
    m_captureWhat = what;
    update();
}

void BounceWindow::keyPressEvent(QKeyEvent *event)
{
    // Time up to the key press first, so space pauses and resumes at this very moment.
    tick();
    // A held space must not toggle pause on and off: only the arrows' rows repeat.
    if (!m_keys.press(event->key(), event->modifiers() & Qt::ShiftModifier, event->isAutoRepeat())) {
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
    QString title = tr("bounce_demo: %1").arg(QString::fromLatin1(materialNames[m_scene.material()]));
    if (!sky.isEmpty())
        title += tr(", sky %1").arg(sky);
    if (m_scene.paused())
        title += tr(" (paused)");
    setTitle(title);
}

} // namespace rt::bounce
