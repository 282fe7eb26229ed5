// Tests for app/window/BackgroundSceneLoader: scene files are read off the calling
// (UI) thread, the result comes back on it, and only the newest request is reported.
#include "window/BackgroundSceneLoader.h"

#include "support/TestSupport.h"

#include <QSignalSpy>
#include <QThread>
#include <QtTest>

using namespace rt;

class BackgroundSceneLoaderTest : public QObject {
    Q_OBJECT

    static QString scene(const char *name) { return test::scenesDir() + QLatin1Char('/') + QLatin1String(name); }

    // What `loaded` reported (a QSignalSpy cannot hold a Scene).
    struct Loaded {
        int count = 0;
        QString path, context;
        std::size_t spheres = 0;
        QThread *thread = nullptr;
    };
    static void record(BackgroundSceneLoader &loader, Loaded &into)
    {
        connect(&loader, &BackgroundSceneLoader::loaded, &loader,
            [&into](const QString &path, const Scene &s, const QString &context) {
                into = {into.count + 1, path, context, s.spheres.size(), QThread::currentThread()};
            });
    }

private slots:
    void loadReturnsAtOnceAndReportsTheSceneOnTheCallersThread()
    {
        BackgroundSceneLoader loader;
        Loaded loaded;
        record(loader, loaded);
        loader.load(scene("default.json"), QStringLiteral("context"));
        // The file (with its skybox and texture) is still being read: load() did not wait.
        QVERIFY(loader.isLoading());
        QCOMPARE(loaded.count, 0);
        QTRY_COMPARE_WITH_TIMEOUT(loaded.count, 1, 10000);
        QCOMPARE(loaded.thread, QThread::currentThread());
        QVERIFY(loaded.spheres > 0);
        QCOMPARE(loaded.context, QStringLiteral("context"));
        QVERIFY(!loader.isLoading());
    }

    void refusedFileIsReportedWithItsMessage()
    {
        BackgroundSceneLoader loader;
        QSignalSpy refused(&loader, &BackgroundSceneLoader::refused);
        loader.load(test::testDataDir() + QStringLiteral("/bad_scenes/texture_damaged_png.json"), QString());
        QTRY_COMPARE_WITH_TIMEOUT(refused.count(), 1, 10000);
        const QString message = refused.first().at(1).toString();
        qInfo("%s", qPrintable(message));
        QVERIFY(message.contains(QStringLiteral("materials.red.texture")));
        QVERIFY(message.contains(QStringLiteral("damaged PNG")));
    }

    void onlyTheNewestRequestIsReported()
    {
        BackgroundSceneLoader loader;
        Loaded loaded;
        record(loader, loaded);
        QSignalSpy refused(&loader, &BackgroundSceneLoader::refused);
        loader.load(scene("default.json"), QString());
        loader.load(test::testDataDir() + QStringLiteral("/bad_scenes/texture_damaged_png.json"), QString());
        loader.load(scene("glass_ball.json"), QString());
        QTRY_VERIFY_WITH_TIMEOUT(!loader.isLoading(), 10000);
        QCOMPARE(refused.count(), 0);
        QCOMPARE(loaded.count, 1);
        QVERIFY(loaded.path.endsWith(QStringLiteral("glass_ball.json")));
    }
};

QTEST_GUILESS_MAIN(BackgroundSceneLoaderTest)
#include "test_background_scene_loader.moc"
