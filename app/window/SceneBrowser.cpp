#include "window/SceneBrowser.h"

#include <QDir>
#include <QFileInfo>

#include <utility>

namespace rt {

SceneBrowser::SceneBrowser(QString folder)
    : m_folder(std::move(folder))
{
}

QStringList SceneBrowser::scenes() const
{
    const QDir dir(m_folder);
    QStringList paths;
    for (const QString &name : dir.entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name))
        paths << dir.absoluteFilePath(name);
    return paths;
}

void SceneBrowser::setCurrent(const QString &path)
{
    m_current = path.isEmpty() ? QString() : QFileInfo(path).absoluteFilePath();
}

QString SceneBrowser::step(int direction)
{
    const QStringList paths = scenes();
    if (paths.isEmpty())
        return QString();
    const int count = static_cast<int>(paths.size());
    const int current = static_cast<int>(paths.indexOf(m_current));
    const int next
        = current < 0 ? (direction > 0 ? 0 : count - 1) : (current + (direction > 0 ? 1 : -1) + count) % count;
    m_current = paths[next];
    return m_current;
}

} // namespace rt
