// Replays every input the fuzz targets start from or have found through the very code they
// run (FuzzInputs.cpp), in the ordinary build: tests/data/fuzz_regressions/<target>/ (each
// finding, kept once it was fixed) and tests/fuzz/seeds/. An input passes when the loader
// accepts it or refuses it with its own error; a crash, or any other exception, fails.
// The sanitizer build (RT_SANITIZE) runs the same replay under ASan and UBSan.
#include "FuzzInputs.h"
#include "support/TestSupport.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <cstdint>
#include <exception>
#include <functional>

namespace {

QStringList filesIn(const QString &folder)
{
    QStringList paths;
    for (const QFileInfo &info : QDir(folder).entryInfoList(QDir::Files, QDir::Name))
        paths << info.filePath();
    return paths;
}

} // namespace

class FuzzRegressionsTest : public QObject {
    Q_OBJECT

    using Input = std::function<void(const std::uint8_t *, std::size_t)>;

    void replay(const QStringList &folders, const Input &input)
    {
        int count = 0;
        for (const QString &folder : folders)
            for (const QString &path : filesIn(folder)) {
                QFile file(path);
                QVERIFY2(file.open(QIODevice::ReadOnly), qPrintable(path));
                const QByteArray bytes = file.readAll();
                QElapsedTimer clock;
                clock.start();
                try {
                    input(reinterpret_cast<const std::uint8_t *>(bytes.constData()), std::size_t(bytes.size()));
                } catch (const std::exception &e) {
                    QFAIL(qPrintable(path + QStringLiteral(": escaped the loader: ") + QString::fromUtf8(e.what())));
                }
                // Reported, not asserted: a timed test would flake on a busy machine.
                qInfo("%s: %.2f ms", qPrintable(QFileInfo(path).fileName()), double(clock.nsecsElapsed()) / 1e6);
                ++count;
            }
        qInfo("%d inputs replayed", count);
        QVERIFY(count > 0);
    }

private slots:
    void sceneLoaderInputsAreAcceptedOrRefused()
    {
        const QString data = rt::test::testDataDir();
        const std::string baseDir = (data + QStringLiteral("/scene_loader")).toStdString();
        replay({data + QStringLiteral("/fuzz_regressions/scene_loader"),
                   rt::test::sourceDir() + QStringLiteral("/tests/fuzz/seeds/scenes")},
            [&](const std::uint8_t *bytes, std::size_t size) { rt::fuzz::loadSceneBytes(bytes, size, baseDir); });
    }

    void objInputsAreAcceptedOrRefused()
    {
        QTemporaryDir scratch;
        QVERIFY(scratch.isValid());
        const std::string folder = scratch.path().toStdString();
        replay({rt::test::testDataDir() + QStringLiteral("/fuzz_regressions/obj_file"),
                   rt::test::sourceDir() + QStringLiteral("/tests/fuzz/seeds/obj")},
            [&](const std::uint8_t *bytes, std::size_t size) { rt::fuzz::loadObjBytes(bytes, size, folder); });
    }

    void imageInputsAreAcceptedOrRefused()
    {
        QTemporaryDir scratch;
        QVERIFY(scratch.isValid());
        const std::string folder = scratch.filePath(QStringLiteral("faces")).toStdString();
        replay({rt::test::testDataDir() + QStringLiteral("/fuzz_regressions/image_loading"),
                   rt::test::sourceDir() + QStringLiteral("/tests/fuzz/seeds/images")},
            [&](const std::uint8_t *bytes, std::size_t size) { rt::fuzz::loadImageBytes(bytes, size, folder); });
    }
};

QTEST_GUILESS_MAIN(FuzzRegressionsTest)
#include "test_fuzz_regressions.moc"
