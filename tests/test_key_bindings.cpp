// Tests for app/ui/KeyBindings: the one table that handles a window's keys and writes
// its F1 help.
#include "ui/KeyBindings.h"

#include <QtTest>

using namespace rt;

class KeyBindingsTest : public QObject {
    Q_OBJECT
private slots:
    void aPressedKeyRunsItsRowsActionWithShift()
    {
        KeyBindings keys("KeyBindingsTest");
        int forward = 0, backward = 0;
        keys.addPress({Qt::Key_N}, "N, Shift+N", "next / previous",
            [&](const KeyBindings::KeyPress &press) { ++(press.shifted ? backward : forward); });
        QVERIFY(keys.press(Qt::Key_N, false));
        QVERIFY(keys.press(Qt::Key_N, true));
        QVERIFY(keys.press(Qt::Key_N, true));
        QCOMPARE(forward, 1);
        QCOMPARE(backward, 2);
    }

    void everyKeyOfARowRunsTheSameAction()
    {
        KeyBindings keys("KeyBindingsTest");
        int presses = 0;
        keys.addPress({Qt::Key_Plus, Qt::Key_Equal}, "+", "more",
            [&](const KeyBindings::KeyPress &press) { presses += press.key == Qt::Key_Plus ? 1 : 10; });
        QVERIFY(keys.press(Qt::Key_Plus, false));
        QVERIFY(keys.press(Qt::Key_Equal, false));
        QCOMPARE(presses, 11); // the action is told which key it was
    }

    void autoRepeatPressesOnlyRepeatingRows()
    {
        KeyBindings keys("KeyBindingsTest");
        int toggles = 0, steps = 0;
        keys.addPress({Qt::Key_Space}, "Space", "pause", [&](const KeyBindings::KeyPress &) { ++toggles; });
        keys.addRepeating({Qt::Key_Left}, "Left", "light", [&](const KeyBindings::KeyPress &) { ++steps; });
        for (const bool repeat : {false, true, true}) {
            QVERIFY(keys.press(Qt::Key_Space, false, repeat));
            QVERIFY(keys.press(Qt::Key_Left, false, repeat));
        }
        QCOMPARE(toggles, 1);
        QCOMPARE(steps, 3);
    }

    void unboundHeldAndMouseRowsRunNothing()
    {
        KeyBindings keys("KeyBindingsTest");
        keys.addHeld({Qt::Key_W}, "W", "fly");
        keys.addMouse("wheel", "zoom");
        QVERIFY(!keys.press(Qt::Key_X, false));
        QVERIFY(!keys.press(Qt::Key_W, false));
        QVERIFY(keys.isHeld(Qt::Key_W));
        QVERIFY(!keys.isHeld(Qt::Key_X));
    }

    void everyRowIsAHelpLineInTableOrder()
    {
        // A row added to the table is in the help without anything else to write.
        KeyBindings keys("KeyBindingsTest");
        keys.addMouse("wheel", "closer / farther");
        keys.addHeld({Qt::Key_W}, "W", "fly forward");
        keys.addPress({Qt::Key_F1}, "F1", "this help", [](const KeyBindings::KeyPress &) {});
        QCOMPARE(
            keys.helpLines(), (QStringList {"Controls", "wheel\tcloser / farther", "W\tfly forward", "F1\tthis help"}));
        keys.addPress({Qt::Key_H}, "H", "a new view", [](const KeyBindings::KeyPress &) {});
        QCOMPARE(keys.helpLines().size(), 5);
        QCOMPARE(keys.helpLines().last(), QStringLiteral("H\ta new view"));
    }
};

QTEST_GUILESS_MAIN(KeyBindingsTest)
#include "test_key_bindings.moc"
