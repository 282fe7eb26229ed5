// Watches the scene file the window shows, for live reload on save.
//
// Editors save in different ways: in place, or by writing a temporary file and
// renaming it over the old one (vim, most IDEs). A rename replaces the watched inode,
// after which QFileSystemWatcher silently stops watching the path; so the folder is
// watched too, and the file is re-added whenever it appears again. Notifications are
// settled for a moment (a save is several file-system events) and the content
// compared, so one save gives one sceneChanged and touching other files in the
// folder gives none.
#pragma once

#include <QByteArray>
#include <QFileSystemWatcher>
#include <QObject>
#include <QString>
#include <QTimer>

namespace rt {

class SceneWatcher : public QObject {
    Q_OBJECT
public:
    // How long notifications must be quiet before the file is read.
    static constexpr int settleMs = 100;

    explicit SceneWatcher(QObject *parent = nullptr);

    // Watches path from now on (its current content counts as seen); empty stops.
    void watch(const QString &path);
    QString path() const { return m_path; }
    // Whether the file itself is being watched right now (false while it is deleted).
    bool isWatchingFile() const;

signals:
    // The file exists again with content other than the last seen.
    void sceneChanged(const QString &path);

private:
    void scheduleCheck();
    void check();
    void addPaths();

    QFileSystemWatcher m_watcher;
    QTimer m_settle;
    QString m_path;
    QByteArray m_lastContent;
};

} // namespace rt
