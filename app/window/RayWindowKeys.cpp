// The RayWindow's keys: one table (bindKeys) that both handles them and writes the F1
// help, and the held keys that fly the view. docs/ray-window.md describes each control.
#include "window/RayWindow.h"

#include <QKeyEvent>

namespace rt {

using KeyPress = KeyBindings::KeyPress;

namespace {

// The view-frame direction one held key flies in (x right, y up, z forward). The keys
// are the table's held rows (bindKeys).
glm::dvec3 keyDirection(int key)
{
    switch (key) {
    case Qt::Key_W:
    case Qt::Key_Up:
        return {0, 0, 1};
    case Qt::Key_S:
    case Qt::Key_Down:
        return {0, 0, -1};
    case Qt::Key_D:
    case Qt::Key_Right:
        return {1, 0, 0};
    case Qt::Key_A:
    case Qt::Key_Left:
        return {-1, 0, 0};
    case Qt::Key_E:
        return {0, 1, 0};
    case Qt::Key_Q:
        return {0, -1, 0};
    default:
        return {0, 0, 0};
    }
}

} // namespace

// The table, in the order F1 lists it. The labels are translated in the context
// "rt::RayWindow" (app/translations/).
void RayWindow::bindKeys()
{
    KeyBindings &k = m_keys;
    k.addMouse(QT_TRANSLATE_NOOP("rt::RayWindow", "left click"),
        QT_TRANSLATE_NOOP("rt::RayWindow", "track: the mouse orbits the view (click again to leave)"));
    k.addMouse(QT_TRANSLATE_NOOP("rt::RayWindow", "left drag"),
        QT_TRANSLATE_NOOP("rt::RayWindow", "orbit the view around the target"));
    k.addPress({Qt::Key_F11}, QT_TRANSLATE_NOOP("rt::RayWindow", "right click, F11"),
        QT_TRANSLATE_NOOP("rt::RayWindow", "fullscreen on / off"), [this](const KeyPress &) { toggleFullScreen(); });
    k.addMouse(QT_TRANSLATE_NOOP("rt::RayWindow", "wheel"), QT_TRANSLATE_NOOP("rt::RayWindow", "closer / farther"));
    k.addHeld({Qt::Key_W, Qt::Key_S, Qt::Key_Up, Qt::Key_Down}, QT_TRANSLATE_NOOP("rt::RayWindow", "W S, Up Down"),
        QT_TRANSLATE_NOOP("rt::RayWindow", "fly forward / back"));
    k.addHeld({Qt::Key_A, Qt::Key_D, Qt::Key_Left, Qt::Key_Right},
        QT_TRANSLATE_NOOP("rt::RayWindow", "A D, Left Right"), QT_TRANSLATE_NOOP("rt::RayWindow", "fly left / right"));
    k.addHeld({Qt::Key_Q, Qt::Key_E}, QT_TRANSLATE_NOOP("rt::RayWindow", "Q E"),
        QT_TRANSLATE_NOOP("rt::RayWindow", "fly down / up"));
    k.addPress({Qt::Key_R}, QT_TRANSLATE_NOOP("rt::RayWindow", "R"),
        QT_TRANSLATE_NOOP("rt::RayWindow", "reset the view to the scene's camera"),
        [this](const KeyPress &) { resetView(); });
    k.addPress({Qt::Key_Space}, QT_TRANSLATE_NOOP("rt::RayWindow", "Space"),
        QT_TRANSLATE_NOOP("rt::RayWindow", "pause / resume a moving scene"),
        [this](const KeyPress &) { togglePause(); });
    k.addPress({Qt::Key_1, Qt::Key_2, Qt::Key_3, Qt::Key_4, Qt::Key_5, Qt::Key_6, Qt::Key_7, Qt::Key_8, Qt::Key_9},
        QT_TRANSLATE_NOOP("rt::RayWindow", "1 - 9"),
        QT_TRANSLATE_NOOP("rt::RayWindow", "a moving ball's material (the scene's key_materials)"),
        [this](const KeyPress &press) { chooseMaterial(press.key - Qt::Key_0); });
    k.addPress({Qt::Key_T}, QT_TRANSLATE_NOOP("rt::RayWindow", "T"),
        QT_TRANSLATE_NOOP("rt::RayWindow", "ray tracing / Phong only"), [this](const KeyPress &) { toggleShading(); });
    k.addPress({Qt::Key_Plus, Qt::Key_Equal}, QT_TRANSLATE_NOOP("rt::RayWindow", "+"),
        QT_TRANSLATE_NOOP("rt::RayWindow", "max depth up"),
        [this](const KeyPress &) { changeQuality(qualityStep::maxDepth, +1); });
    k.addPress({Qt::Key_Minus}, QT_TRANSLATE_NOOP("rt::RayWindow", "-"),
        QT_TRANSLATE_NOOP("rt::RayWindow", "max depth down"),
        [this](const KeyPress &) { changeQuality(qualityStep::maxDepth, -1); });
    k.addPress({Qt::Key_BracketRight}, QT_TRANSLATE_NOOP("rt::RayWindow", "]"),
        QT_TRANSLATE_NOOP("rt::RayWindow", "samples per pixel up"),
        [this](const KeyPress &) { changeQuality(qualityStep::samplesPerPixel, +1); });
    k.addPress({Qt::Key_BracketLeft}, QT_TRANSLATE_NOOP("rt::RayWindow", "["),
        QT_TRANSLATE_NOOP("rt::RayWindow", "samples per pixel down"),
        [this](const KeyPress &) { changeQuality(qualityStep::samplesPerPixel, -1); });
    k.addPress({Qt::Key_G}, QT_TRANSLATE_NOOP("rt::RayWindow", "G, Shift+G"),
        QT_TRANSLATE_NOOP("rt::RayWindow", "queue size up / down"),
        [this](const KeyPress &press) { changeQuality(qualityStep::queueSize, press.shifted ? -1 : +1); });
    k.addPress({Qt::Key_M}, QT_TRANSLATE_NOOP("rt::RayWindow", "M, Shift+M"),
        QT_TRANSLATE_NOOP("rt::RayWindow", "min power x10 / /10"),
        [this](const KeyPress &press) { changeQuality(qualityStep::minPower, press.shifted ? -1 : +1); });
    k.addPress({Qt::Key_L}, QT_TRANSLATE_NOOP("rt::RayWindow", "L, Shift+L"),
        QT_TRANSLATE_NOOP("rt::RayWindow", "light samples up / down (area lights)"),
        [this](const KeyPress &press) { changeQuality(qualityStep::lightSamples, press.shifted ? -1 : +1); });
    k.addPress({Qt::Key_U}, QT_TRANSLATE_NOOP("rt::RayWindow", "U, Shift+U"),
        QT_TRANSLATE_NOOP("rt::RayWindow", "resolution up / down (still frames)"),
        [this](const KeyPress &press) { changeQuality(qualityStep::resolution, press.shifted ? -1 : +1); });
    k.addPress({Qt::Key_F2}, QT_TRANSLATE_NOOP("rt::RayWindow", "F2"),
        QT_TRANSLATE_NOOP("rt::RayWindow", "accuracy panel: frame time, rays/s, PSNR against the converged view"),
        [this](const KeyPress &) { setAccuracyVisible(!m_accuracyVisible); });
    k.addPress({Qt::Key_V}, QT_TRANSLATE_NOOP("rt::RayWindow", "V"),
        QT_TRANSLATE_NOOP("rt::RayWindow", "next view: picture, cost heatmap, normals, depth, object id"),
        [this](const KeyPress &) { stepView(); });
    k.addPress({Qt::Key_Y}, QT_TRANSLATE_NOOP("rt::RayWindow", "Y, then click"),
        QT_TRANSLATE_NOOP("rt::RayWindow", "a pixel's rays: its ray tree drawn in the scene and listed (Y hides it)"),
        [this](const KeyPress &) { toggleRayTreePick(); });
    k.addPress({Qt::Key_X}, QT_TRANSLATE_NOOP("rt::RayWindow", "X"),
        QT_TRANSLATE_NOOP("rt::RayWindow", "split: Phong only left, ray tracing right (drag the divider)"),
        [this](const KeyPress &) { toggleSplit(); });
    k.addPress({Qt::Key_F5}, QT_TRANSLATE_NOOP("rt::RayWindow", "F5"),
        QT_TRANSLATE_NOOP("rt::RayWindow", "reflection on / off (all secondary rays)"), [this](const KeyPress &) {
            toggleEffect(&Effects::reflection, QT_TRANSLATE_NOOP("rt::RayWindow", "reflection"));
        });
    k.addPress({Qt::Key_F6}, QT_TRANSLATE_NOOP("rt::RayWindow", "F6"),
        QT_TRANSLATE_NOOP("rt::RayWindow", "refraction on / off (glass reflects as a mirror)"),
        [this](const KeyPress &) {
            toggleEffect(&Effects::refraction, QT_TRANSLATE_NOOP("rt::RayWindow", "refraction"));
        });
    k.addPress({Qt::Key_F7}, QT_TRANSLATE_NOOP("rt::RayWindow", "F7"),
        QT_TRANSLATE_NOOP("rt::RayWindow", "shadows on / off"),
        [this](const KeyPress &) { toggleEffect(&Effects::shadows, QT_TRANSLATE_NOOP("rt::RayWindow", "shadows")); });
    k.addPress({Qt::Key_F8}, QT_TRANSLATE_NOOP("rt::RayWindow", "F8"),
        QT_TRANSLATE_NOOP("rt::RayWindow", "local term on / off (ambient, diffuse, specular)"),
        [this](const KeyPress &) { toggleEffect(&Effects::local, QT_TRANSLATE_NOOP("rt::RayWindow", "local term")); });
    k.addPress({Qt::Key_N}, QT_TRANSLATE_NOOP("rt::RayWindow", "N, Shift+N"),
        QT_TRANSLATE_NOOP("rt::RayWindow", "next / previous scene in scenes/"),
        [this](const KeyPress &press) { stepScene(press.shifted); });
    k.addPress({Qt::Key_K}, QT_TRANSLATE_NOOP("rt::RayWindow", "K, Shift+K"),
        QT_TRANSLATE_NOOP("rt::RayWindow", "next / previous skybox"),
        [this](const KeyPress &press) { stepSkybox(press.shifted); });
    k.addPress({Qt::Key_P}, QT_TRANSLATE_NOOP("rt::RayWindow", "P"),
        QT_TRANSLATE_NOOP("rt::RayWindow", "screenshot (PNG, the traced frame)"),
        [this](const KeyPress &) { saveScreenshot(); });
    k.addPress({Qt::Key_C}, QT_TRANSLATE_NOOP("rt::RayWindow", "C"),
        QT_TRANSLATE_NOOP("rt::RayWindow", "keep this view: camera and settings to a .view.json (--camera)"),
        [this](const KeyPress &) { keepView(); });
    k.addPress({Qt::Key_I}, QT_TRANSLATE_NOOP("rt::RayWindow", "I"),
        QT_TRANSLATE_NOOP("rt::RayWindow", "info overlay on / off"),
        [this](const KeyPress &) { setOverlayVisible(!m_overlayVisible); });
    k.addPress({Qt::Key_F1}, QT_TRANSLATE_NOOP("rt::RayWindow", "F1"), QT_TRANSLATE_NOOP("rt::RayWindow", "this help"),
        [this](const KeyPress &) {
            m_helpVisible = !m_helpVisible;
            renderLater();
        });
    k.addPress({Qt::Key_Escape}, QT_TRANSLATE_NOOP("rt::RayWindow", "Esc"),
        QT_TRANSLATE_NOOP("rt::RayWindow", "leave tracking, then fullscreen, then quit"),
        [this](const KeyPress &) { leaveOrQuit(); });
}

glm::dvec3 RayWindow::flyDirection() const
{
    glm::dvec3 direction(0.0);
    for (int key : m_heldKeys)
        direction += keyDirection(key);
    return direction;
}

void RayWindow::keyPressEvent(QKeyEvent *ev)
{
    // Held keys fly by the motion clock, not by the system's key repeat; and no other
    // action wants repeating (each may recompile the shader).
    if (ev->isAutoRepeat()) {
        ev->accept();
        return;
    }
    const int key = ev->key();
    if (m_keys.isHeld(key)) {
        if (!m_heldKeys.contains(key)) {
            advanceMotion();
            m_heldKeys.insert(key);
            startMotion();
        }
        ev->accept();
        return;
    }
    if (!m_keys.press(key, ev->modifiers() & Qt::ShiftModifier)) {
        QOpenGLWindow::keyPressEvent(ev);
        return;
    }
    ev->accept();
}

void RayWindow::keyReleaseEvent(QKeyEvent *ev)
{
    if (ev->isAutoRepeat()) {
        ev->accept();
        return;
    }
    if (m_heldKeys.contains(ev->key())) {
        // Fly up to this moment with the key still held, so a hold of T ms flies T ms.
        advanceMotion();
        m_heldKeys.remove(ev->key());
        ev->accept();
        return;
    }
    QOpenGLWindow::keyReleaseEvent(ev);
}

} // namespace rt
