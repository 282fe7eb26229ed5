#include "window/SceneWatcher.h"

#include <QDateTime>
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

// A file that does not exist stamps as null, like an unreadable scene file.
QByteArray stamp(const QString &path)
{
    const QFileInfo info(path);
    if (!info.exists())
        return QByteArray();
    return QByteArray::number(info.size()) + ' ' + QByteArray::number(info.lastModified().toMSecsSinceEpoch());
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

void SceneWatcher::watch(const QString &path, const QStringList &readFiles)
{
    m_settle.stop();
    const QStringList watched = m_watcher.files() + m_watcher.directories();
    if (!watched.isEmpty())
        m_watcher.removePaths(watched);
    m_path = path.isEmpty() ? QString() : QFileInfo(path).absoluteFilePath();
    m_lastContent = m_path.isEmpty() ? QByteArray() : readContent(m_path);
    m_readFiles.clear();
    m_lastStamps.clear();
    if (!m_path.isEmpty()) {
        for (const QString &file : readFiles) {
            m_readFiles.append(QFileInfo(file).absoluteFilePath());
            m_lastStamps.append(stamp(m_readFiles.back()));
        }
    }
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
    for (const QString &file : QStringList {m_path} + m_readFiles) {
        const QString folder = QFileInfo(file).absolutePath();
        if (!m_watcher.directories().contains(folder))
            m_watcher.addPath(folder);
        if (!m_watcher.files().contains(file) && QFileInfo::exists(file))
            m_watcher.addPath(file);
    }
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
    if (content.isNull())
        return; // mid-rename: the save is not finished
    bool changed = content != m_lastContent;
    for (int i = 0; i < m_readFiles.size(); ++i) {
        const QByteArray now = stamp(m_readFiles[i]);
        if (!now.isNull() && now != m_lastStamps[i]) {
            m_lastStamps[i] = now;
            changed = true;
        }
    }
    if (!changed)
        return;
    m_lastContent = content;
    emit sceneChanged(m_path);
}

} // namespace rt
