// Tests for app/window/SceneWatcher: live reload survives the ways editors save.
#include "window/SceneWatcher.h"

#include <QDir>
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include <cstdio>

using namespace rt;

namespace {

void writeFile(const QString &path, const QByteArray &content)
{
    QFile file(path);
    QVERIFY2(file.open(QIODevice::WriteOnly | QIODevice::Truncate), qPrintable(path));
    file.write(content);
}

// Waits long enough that a notification that should not come would have come.
constexpr int quietMs = 3 * SceneWatcher::settleMs + 200;
constexpr int arrivalMs = 5000;

} // namespace

class SceneWatcherTest : public QObject {
    Q_OBJECT
private slots:
    void init()
    {
        QVERIFY(m_dir.isValid());
        m_path = m_dir.filePath(QStringLiteral("scene.json"));
        writeFile(m_path, "first");
    }

    void cleanup()
    {
        QDir dir(m_dir.path());
        for (const QString &name : dir.entryList(QDir::Files))
            dir.remove(name);
    }

    void anInPlaceSaveIsSeenOnce()
    {
        SceneWatcher watcher;
        watcher.watch(m_path);
        QSignalSpy changed(&watcher, &SceneWatcher::sceneChanged);
        writeFile(m_path, "second");
        QTRY_COMPARE_WITH_TIMEOUT(changed.count(), 1, arrivalMs);
        QCOMPARE(changed.first().first().toString(), QFileInfo(m_path).absoluteFilePath());
        QTest::qWait(quietMs);
        QCOMPARE(changed.count(), 1);
    }

    void aSaveByRenameIsSeenAndTheFileStaysWatched()
    {
        SceneWatcher watcher;
        watcher.watch(m_path);
        QSignalSpy changed(&watcher, &SceneWatcher::sceneChanged);
        for (const QByteArray &content : {QByteArray("renamed once"), QByteArray("renamed twice")}) {
            const QString temporary = m_path + QStringLiteral(".tmp");
            writeFile(temporary, content);
            QVERIFY(std::rename(qPrintable(temporary), qPrintable(m_path)) == 0);
            QTRY_VERIFY_WITH_TIMEOUT(!changed.isEmpty(), arrivalMs);
            changed.clear();
        }
        QVERIFY(watcher.isWatchingFile());
        writeFile(m_path, "then in place");
        QTRY_COMPARE_WITH_TIMEOUT(changed.count(), 1, arrivalMs);
    }

    void aDeletedAndRecreatedFileIsStillWatched()
    {
        SceneWatcher watcher;
        watcher.watch(m_path);
        QSignalSpy changed(&watcher, &SceneWatcher::sceneChanged);
        QVERIFY(QFile::remove(m_path));
        QTest::qWait(quietMs);
        QCOMPARE(changed.count(), 0); // nothing to load while it is gone
        QVERIFY(!watcher.isWatchingFile());
        writeFile(m_path, "recreated");
        QTRY_COMPARE_WITH_TIMEOUT(changed.count(), 1, arrivalMs);
        QTRY_VERIFY_WITH_TIMEOUT(watcher.isWatchingFile(), arrivalMs);
        writeFile(m_path, "edited after");
        QTRY_COMPARE_WITH_TIMEOUT(changed.count(), 2, arrivalMs);
    }

    void otherFilesInTheFolderAndUnchangedSavesAreIgnored()
    {
        SceneWatcher watcher;
        watcher.watch(m_path);
        QSignalSpy changed(&watcher, &SceneWatcher::sceneChanged);
        writeFile(m_dir.filePath(QStringLiteral("screenshot.png")), "not the scene");
        writeFile(m_path, "first"); // saved without a change
        QTest::qWait(quietMs);
        QCOMPARE(changed.count(), 0);
    }

    void watchingAnotherFileForgetsTheFirst()
    {
        const QString other = m_dir.filePath(QStringLiteral("other.json"));
        writeFile(other, "other");
        SceneWatcher watcher;
        watcher.watch(m_path);
        watcher.watch(other);
        QSignalSpy changed(&watcher, &SceneWatcher::sceneChanged);
        writeFile(m_path, "edited, but no longer shown");
        QTest::qWait(quietMs);
        QCOMPARE(changed.count(), 0);
        writeFile(other, "edited");
        QTRY_COMPARE_WITH_TIMEOUT(changed.count(), 1, arrivalMs);
        QCOMPARE(changed.first().first().toString(), QFileInfo(other).absoluteFilePath());
    }

    // A scene's meshes are read from their own files: saving one reloads the scene (one
    // signal, with the scene's path), even in another folder; saving the scene again
    // still works after it.
    void anEditOfAFileTheSceneReadsIsSeenOnce()
    {
        QVERIFY(QDir(m_dir.path()).mkpath(QStringLiteral("meshes")));
        const QString mesh = m_dir.filePath(QStringLiteral("meshes/ball.obj"));
        writeFile(mesh, "v 0 0 0\n");
        SceneWatcher watcher;
        watcher.watch(m_path, {mesh});
        QSignalSpy changed(&watcher, &SceneWatcher::sceneChanged);
        writeFile(mesh, "v 0 0 0\nv 1 0 0\n");
        QTRY_COMPARE_WITH_TIMEOUT(changed.count(), 1, arrivalMs);
        QCOMPARE(changed.first().first().toString(), QFileInfo(m_path).absoluteFilePath());
        QTest::qWait(quietMs);
        QCOMPARE(changed.count(), 1);
        writeFile(m_path, "second");
        QTRY_COMPARE_WITH_TIMEOUT(changed.count(), 2, arrivalMs);
        QDir(m_dir.filePath(QStringLiteral("meshes"))).removeRecursively();
    }

    void anEmptyPathWatchesNothing()
    {
        SceneWatcher watcher;
        watcher.watch(m_path);
        watcher.watch(QString());
        QSignalSpy changed(&watcher, &SceneWatcher::sceneChanged);
        writeFile(m_path, "edited");
        QTest::qWait(quietMs);
        QCOMPARE(changed.count(), 0);
        QVERIFY(!watcher.isWatchingFile());
    }

private:
    QTemporaryDir m_dir;
    QString m_path;
};

QTEST_GUILESS_MAIN(SceneWatcherTest)
#include "test_scene_watcher.moc"
