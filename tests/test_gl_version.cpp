// Tests for app/glcore/GlVersion: which OpenGL the ray tracer accepts (4.1 core or later),
// read from the GL_VERSION strings drivers report, and the one message that refuses less.
#include "glcore/GlVersion.h"

#include <QtTest>

using namespace rt;

class GlVersionTest : public QObject {
    Q_OBJECT
private slots:
    void readsTheVersionAtTheStartOfGlVersion_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<int>("major");
        QTest::addColumn<int>("minor");
        // As Mesa, macOS, NVIDIA and AMD write them; GLES and garbage read as no version.
        QTest::newRow("mesa core") << "4.5 (Core Profile) Mesa 22.3.6" << 4 << 5;
        QTest::newRow("mesa overridden") << "4.1 (Core Profile) Mesa 22.3.6" << 4 << 1;
        QTest::newRow("mesa compatibility") << "3.3 (Compatibility Profile) Mesa 22.3.6" << 3 << 3;
        QTest::newRow("macos") << "4.1 Metal - 83.1" << 4 << 1;
        QTest::newRow("nvidia") << "4.6.0 NVIDIA 535.54.03" << 4 << 6;
        QTest::newRow("two-digit minor") << "4.10 Future" << 4 << 10;
        QTest::newRow("gles") << "OpenGL ES 3.2 Mesa 22.3.6" << 0 << 0;
        QTest::newRow("empty") << "" << 0 << 0;
        QTest::newRow("no minor") << "4." << 0 << 0;
        QTest::newRow("no dot") << "45" << 0 << 0;
    }

    void readsTheVersionAtTheStartOfGlVersion()
    {
        QFETCH(QString, text);
        QFETCH(int, major);
        QFETCH(int, minor);
        const GlVersion version = parseGlVersion(text.toStdString());
        QCOMPARE(version.major, major);
        QCOMPARE(version.minor, minor);
    }

    void acceptsFourOneAndLater()
    {
        for (const GlVersion version :
            {GlVersion {4, 1}, GlVersion {4, 2}, GlVersion {4, 5}, GlVersion {4, 6}, GlVersion {5, 0}})
            QVERIFY2(glVersionRefusal(version).empty(), glVersionText(version).c_str());
    }

    void refusesLessNamingTheVersionGotAndTheOneNeeded()
    {
        for (const GlVersion version : {GlVersion {4, 0}, GlVersion {3, 3}, GlVersion {2, 1}, GlVersion {1, 0}}) {
            const QString refusal = QString::fromStdString(glVersionRefusal(version));
            qInfo("%s: %s", glVersionText(version).c_str(), qPrintable(refusal));
            QVERIFY(refusal.contains(QString::fromStdString(glVersionText(version))));
            QVERIFY(refusal.contains(QStringLiteral("4.1 core")));
            QVERIFY(!refusal.contains(QLatin1Char('\n'))); // one message, one line
        }
        // No version read at all (no context, a GLES string) is said so, not as "0.0".
        const QString unknown = QString::fromStdString(glVersionRefusal({}));
        QVERIFY(!unknown.isEmpty());
        QVERIFY(!unknown.contains(QStringLiteral("0.0")));
        QVERIFY(unknown.contains(QStringLiteral("4.1 core")));
    }

    void asksForTheHighestVersionFirst()
    {
        // 4.5 first, then down to 4.1, every one of them enough for the tracer.
        QCOMPARE(tracerContextVersions.front().major, 4);
        QCOMPARE(tracerContextVersions.front().minor, 5);
        QCOMPARE(tracerContextVersions.back().major, tracerMinimumGlVersion.major);
        QCOMPARE(tracerContextVersions.back().minor, tracerMinimumGlVersion.minor);
        for (std::size_t i = 1; i < tracerContextVersions.size(); ++i)
            QVERIFY(tracerContextVersions[i] < tracerContextVersions[i - 1]);
        QCOMPARE(glVersionText(tracerMinimumGlVersion), std::string("4.1"));
    }
};

QTEST_GUILESS_MAIN(GlVersionTest)
#include "test_gl_version.moc"
