// Tests for app/window/SceneBrowser: N / Shift+N over a folder of scenes, on a folder
// the test makes (not the sample scenes, whose list changes).
#include "window/SceneBrowser.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QtTest>

using namespace rt;

namespace {

void touch(const QString &path)
{
    QFile file(path);
    QVERIFY2(file.open(QIODevice::WriteOnly), qPrintable(path));
}

QString name(const QString &path)
{
    return QFileInfo(path).fileName();
}

} // namespace

class SceneBrowserTest : public QObject {
    Q_OBJECT
private slots:
    void init()
    {
        m_dir = std::make_unique<QTemporaryDir>();
        QVERIFY(m_dir->isValid());
        // Written out of order, and with files that are not scenes.
        for (const char *file : {"c.json", "a.json", "b.json", "notes.txt", "d.json.bak"})
            touch(m_dir->filePath(QLatin1String(file)));
        QVERIFY(QDir(m_dir->path()).mkdir(QStringLiteral("folder.json")));
    }

    void listsOnlyJsonFilesSortedByName()
    {
        const SceneBrowser browser(m_dir->path());
        QStringList names;
        for (const QString &path : browser.scenes()) {
            QVERIFY(QFileInfo(path).isAbsolute());
            names << name(path);
        }
        QCOMPARE(names, (QStringList {"a.json", "b.json", "c.json"}));
    }

    void nextFromNoSceneIsTheFirstAndPreviousTheLast()
    {
        SceneBrowser forward(m_dir->path());
        QCOMPARE(name(forward.step(+1)), QStringLiteral("a.json"));
        SceneBrowser backward(m_dir->path());
        QCOMPARE(name(backward.step(-1)), QStringLiteral("c.json"));
    }

    void stepsWrapAroundBothWays()
    {
        SceneBrowser browser(m_dir->path());
        browser.setCurrent(m_dir->filePath(QStringLiteral("b.json")));
        QCOMPARE(name(browser.step(+1)), QStringLiteral("c.json"));
        QCOMPARE(name(browser.step(+1)), QStringLiteral("a.json"));
        QCOMPARE(name(browser.step(-1)), QStringLiteral("c.json"));
        QCOMPARE(name(browser.step(-1)), QStringLiteral("b.json"));
        QCOMPARE(browser.current(), QFileInfo(m_dir->filePath(QStringLiteral("b.json"))).absoluteFilePath());
    }

    void aSceneFromElsewhereStartsAtTheEnds()
    {
        // The window opened on a scene outside the folder (or the built-in one).
        SceneBrowser browser(m_dir->path());
        browser.setCurrent(QStringLiteral("/elsewhere/scene.json"));
        QCOMPARE(name(browser.step(+1)), QStringLiteral("a.json"));
        browser.setCurrent(QString());
        QCOMPARE(name(browser.step(-1)), QStringLiteral("c.json"));
    }

    void aRelativeCurrentPathIsFoundInTheFolder()
    {
        SceneBrowser browser(m_dir->path());
        const QString previous = QDir::currentPath();
        QDir::setCurrent(m_dir->path());
        browser.setCurrent(QStringLiteral("a.json"));
        QDir::setCurrent(previous);
        QCOMPARE(name(browser.step(+1)), QStringLiteral("b.json"));
    }

    void anEmptyFolderGivesNoScene()
    {
        QTemporaryDir empty;
        SceneBrowser browser(empty.path());
        QVERIFY(browser.step(+1).isEmpty());
        QVERIFY(browser.current().isEmpty());
    }

    void aSceneAddedLaterIsSteppedTo()
    {
        // The folder is read at each step: a scene saved while the window runs is there.
        SceneBrowser browser(m_dir->path());
        browser.setCurrent(m_dir->filePath(QStringLiteral("c.json")));
        touch(m_dir->filePath(QStringLiteral("d.json")));
        QCOMPARE(name(browser.step(+1)), QStringLiteral("d.json"));
    }

private:
    std::unique_ptr<QTemporaryDir> m_dir;
};

QTEST_GUILESS_MAIN(SceneBrowserTest)
#include "test_scene_browser.moc"
