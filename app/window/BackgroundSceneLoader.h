// Loads scene files on a worker thread, so that a slow or hostile file (a big texture,
// a damaged image) never freezes the window: the UI keeps drawing the last good scene
// while the file is read, and a load that is refused changes nothing but the message.
// The loader's own limits and image budget (docs/image-loading.md) bound each load.
#pragma once

#include "scene/Scene.h"

#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include <memory>

namespace rt {

class BackgroundSceneLoader : public QObject {
    Q_OBJECT
public:
    explicit BackgroundSceneLoader(QObject *parent = nullptr);
    // Waits for a load still running (bounded by the loader's time budget).
    ~BackgroundSceneLoader() override;

    // Starts reading path. A newer request supersedes an older one: only the result of
    // the last request is reported. context travels with the result, for its message.
    void load(const QString &path, const QString &context);
    bool isLoading() const { return m_running > 0; }

signals:
    // In the loader's (the UI) thread, once the file is read and validated.
    void loaded(const QString &path, const rt::Scene &scene, const QString &context);
    void refused(const QString &path, const QString &message, const QString &context);

private:
    struct Result {
        std::shared_ptr<const Scene> scene; // null when refused
        QString error;
    };

    int m_running = 0;
    quint64 m_latest = 0; // the request whose result is reported
};

} // namespace rt
