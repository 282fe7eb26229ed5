#include "window/BackgroundSceneLoader.h"

#include "scene/SceneLoader.h"

#include <QtConcurrent/QtConcurrentRun>

#include <exception>

namespace rt {

BackgroundSceneLoader::BackgroundSceneLoader(QObject *parent)
    : QObject(parent)
{
}

BackgroundSceneLoader::~BackgroundSceneLoader()
{
    for (auto *watcher : findChildren<QFutureWatcher<Result> *>())
        watcher->waitForFinished();
}

void BackgroundSceneLoader::load(const QString &path, const QString &context)
{
    const quint64 request = ++m_latest;
    ++m_running;
    auto *watcher = new QFutureWatcher<Result>(this);
    connect(watcher, &QFutureWatcher<Result>::finished, this, [this, watcher, request, path, context] {
        --m_running;
        const Result result = watcher->result();
        watcher->deleteLater();
        if (request != m_latest)
            return;
        if (result.scene)
            emit loaded(path, *result.scene, context);
        else
            emit refused(path, result.error, context);
    });
    watcher->setFuture(QtConcurrent::run([path]() -> Result {
        try {
            return {std::make_shared<const Scene>(loadSceneFile(path.toStdString())), QString()};
        } catch (const std::exception &e) {
            return {nullptr, QString::fromStdString(e.what())};
        }
    }));
}

} // namespace rt
