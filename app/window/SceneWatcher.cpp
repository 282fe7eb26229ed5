#include "window/SceneWatcher.h"

#include <QFile>
#include <QFileInfo>

namespace rt {

namespace {

// A file that cannot be read (deleted, or mid-rename) reads as null: distinct from
// any content, including an empty file.
QByteArray readContent(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return QByteArray();
    QByteArray content = file.readAll();
    return content.isNull() ? QByteArray("") : content;
}

} // namespace

SceneWatcher::SceneWatcher(QObject *parent)
    : QObject(parent)
{
    m_settle.setSingleShot(true);
    m_settle.setInterval(settleMs);
    connect(&m_settle, &QTimer::timeout, this, &SceneWatcher::check);
    connect(&m_watcher, &QFileSystemWatcher::fileChanged, this, &SceneWatcher::scheduleCheck);
    connect(&m_watcher, &QFileSystemWatcher::directoryChanged, this, &SceneWatcher::scheduleCheck);
}

void SceneWatcher::watch(const QString &path)
{
    m_settle.stop();
    const QStringList watched = m_watcher.files() + m_watcher.directories();
    if (!watched.isEmpty())
        m_watcher.removePaths(watched);
    m_path = path.isEmpty() ? QString() : QFileInfo(path).absoluteFilePath();
    m_lastContent = m_path.isEmpty() ? QByteArray() : readContent(m_path);
    addPaths();
}

bool SceneWatcher::isWatchingFile() const
{
    return !m_path.isEmpty() && m_watcher.files().contains(m_path);
}

void SceneWatcher::addPaths()
{
    if (m_path.isEmpty())
        return;
    const QString folder = QFileInfo(m_path).absolutePath();
    if (!m_watcher.directories().contains(folder))
        m_watcher.addPath(folder);
    if (!m_watcher.files().contains(m_path) && QFileInfo::exists(m_path))
        m_watcher.addPath(m_path);
}

void SceneWatcher::scheduleCheck()
{
    // A rename drops the file from the watch list at once; re-adding it here, not only
    // when settled, keeps a save that follows quickly from being missed.
    addPaths();
    m_settle.start();
}

void SceneWatcher::check()
{
    addPaths();
    const QByteArray content = readContent(m_path);
    if (content.isNull() || content == m_lastContent)
        return;
    m_lastContent = content;
    emit sceneChanged(m_path);
}

} // namespace rt
