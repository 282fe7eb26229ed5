// SceneBrowser: N / Shift+N over the sample scenes (the folder sampleSceneDir(), its
// *.json files by name), apart from the window so tests reach it without a display.
//
// The browser remembers the scene last stepped to, shown or refused: the next step goes
// on from there, past a broken scene, not back to it. A scene opened by other means
// (the command line, a reload) becomes the current one with setCurrent.
#pragma once

#include <QString>
#include <QStringList>

namespace rt {

class SceneBrowser {
public:
    explicit SceneBrowser(QString folder);

    QString folder() const { return m_folder; }
    // The scenes of the folder now, absolute paths sorted by file name.
    QStringList scenes() const;

    void setCurrent(const QString &path);
    QString current() const { return m_current; }

    // Steps to the next (direction > 0) or previous scene, wrapping around; from a scene
    // not in the folder (or none) the first or the last. Returns the new current path,
    // or an empty string when the folder holds no scene.
    QString step(int direction);

private:
    QString m_folder;
    QString m_current; // absolute, or empty
};

} // namespace rt
