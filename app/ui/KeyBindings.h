// KeyBindings: one table of a window's controls, from which both the key handling and
// the F1 help come. A row added here is a key that works and a line in the help: the
// two cannot drift apart. Both the RayWindow and bounce_demo's window build one.
//
// Labels are untranslated source strings marked with QT_TRANSLATE_NOOP(context, ...);
// helpLines() translates them in that context, so lupdate finds them where the table
// is written.
#pragma once

#include <QString>
#include <QStringList>

#include <functional>
#include <vector>

namespace rt {

class KeyBindings {
public:
    // One press: the key (a row may bind several: 1-5) and whether Shift was held (N
    // steps forward, Shift+N back). Caps Lock is not Shift: Qt reports a letter's key()
    // the same with Caps Lock on or off (only text() changes case), so a row matches
    // either way.
    struct KeyPress {
        int key;
        bool shifted;
    };
    using Action = std::function<void(const KeyPress &)>;

    struct Row {
        std::vector<int> keys; // Qt::Key values; empty for a mouse control
        const char *controls; // e.g. "N, Shift+N"
        const char *action; // e.g. "next / previous scene in scenes/"
        Action onPress; // empty for held keys and mouse controls
        bool held; // acts while held (the window tracks it), not once per press
        bool repeats; // the system's auto-repeat presses it again (moving a light)
    };

    // translationContext names the lupdate context of every label of this table.
    explicit KeyBindings(const char *translationContext);

    // A key that acts once per press; auto-repeats of it are ignored.
    void addPress(std::vector<int> keys, const char *controls, const char *action, Action onPress);
    // A key that acts on each press and on each auto-repeat while it is held down.
    void addRepeating(std::vector<int> keys, const char *controls, const char *action, Action onPress);
    // A key that acts while it is held (flying): the window asks isHeld() and tracks it.
    void addHeld(std::vector<int> keys, const char *controls, const char *action);
    // A mouse control: a line in the help, no key.
    void addMouse(const char *controls, const char *action);

    // Runs the action bound to key, unless autoRepeat and the row does not repeat;
    // false if key has no action (none bound, or a held key).
    bool press(int key, bool shifted, bool autoRepeat = false) const;
    bool isHeld(int key) const;
    const std::vector<Row> &rows() const { return m_rows; }

    // The help: a heading, then one "controls\taction" line per row in table order,
    // translated (OverlayPainter sets such lines in two columns).
    QStringList helpLines() const;
    // One row's help line, translated.
    QString helpLine(const Row &row) const;

private:
    const Row *rowFor(int key) const;

    const char *m_context;
    std::vector<Row> m_rows;
};

} // namespace rt
