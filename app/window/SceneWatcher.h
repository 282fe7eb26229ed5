// Watches the scene file the window shows, and the files it reads (its meshes' OBJ
// files), for live reload on save.
//
// Editors save in different ways: in place, or by writing a temporary file and
// renaming it over the old one (vim, most IDEs). A rename replaces the watched inode,
// after which QFileSystemWatcher silently stops watching the path; so the folder is
// watched too, and the file is re-added whenever it appears again. Notifications are
// settled for a moment (a save is several file-system events) and the content
// compared, so one save gives one sceneChanged and touching other files in the
// folder gives none. The scene file is compared by content; the files it reads by size
// and modification time, since an OBJ file may be hundreds of megabytes.
#pragma once

#include <QByteArray>
#include <QFileSystemWatcher>
#include <QList>
#include <QObject>
#include <QString>
#include <QStringList>
#include <QTimer>

namespace rt {

class SceneWatcher : public QObject {
    Q_OBJECT
public:
    // How long notifications must be quiet before the file is read.
    static constexpr int settleMs = 100;

    explicit SceneWatcher(QObject *parent = nullptr);

    // Watches path and the files it reads from now on (what they hold now counts as
    // seen); an empty path stops.
    void watch(const QString &path, const QStringList &readFiles = {});
    QString path() const { return m_path; }
    QStringList readFiles() const { return m_readFiles; }
    // Whether the file itself is being watched right now (false while it is deleted).
    bool isWatchingFile() const;

signals:
    // The scene file exists with content other than the last seen, or one of the files
    // it reads exists and has changed (emitted with the scene file's path).
    void sceneChanged(const QString &path);

private:
    void scheduleCheck();
    void check();
    void addPaths();

    QFileSystemWatcher m_watcher;
    QTimer m_settle;
    QString m_path;
    QByteArray m_lastContent;
    QStringList m_readFiles; // absolute
    QList<QByteArray> m_lastStamps; // size and modification time, by m_readFiles
};

} // namespace rt
