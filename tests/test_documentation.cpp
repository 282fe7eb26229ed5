// The documentation says what the tree holds: the README's layout names every folder of
// app/, docs/README.md indexes every page of docs/, every relative link of the READMEs
// and docs/ reaches a file, and no picture the tree ships or shows (docs/, scenes/,
// skyboxes/, packaging/) carries a path of the machine that made it in its PNG text (a
// tool's command line, say).
#include "support/TestSupport.h"

#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QtTest>

namespace {

QString readText(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        qFatal("cannot read %s", qPrintable(path));
    return QString::fromUtf8(file.readAll());
}

// The README, its translation and every page of docs/, as paths relative to the source folder.
QStringList documentationFiles()
{
    QStringList files {QStringLiteral("README.md"), QStringLiteral("README.zh-CN.md")};
    const QDir docs(rt::test::sourceDir() + QStringLiteral("/docs"));
    for (const QString &page : docs.entryList({QStringLiteral("*.md")}, QDir::Files, QDir::Name))
        files << QStringLiteral("docs/") + page;
    return files;
}

// The text of every tEXt, zTXt and iTXt chunk of a PNG file (keyword and text as stored;
// compressed text is searched as its bytes, where a path would show only uncompressed).
// Empty with a message in `error` when the file is not a PNG or a chunk runs past its end.
QStringList pngTextChunks(const QString &path, QString &error)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        error = QStringLiteral("cannot read");
        return {};
    }
    const QByteArray bytes = file.readAll();
    if (!bytes.startsWith(QByteArrayLiteral("\x89PNG\r\n\x1a\n"))) {
        error = QStringLiteral("not a PNG");
        return {};
    }
    QStringList texts;
    int at = 8;
    while (at + 12 <= bytes.size()) {
        const auto byte = [&](int i) { return static_cast<quint32>(static_cast<unsigned char>(bytes[i])); };
        const quint32 length = byte(at) << 24 | byte(at + 1) << 16 | byte(at + 2) << 8 | byte(at + 3);
        const QByteArray type = bytes.mid(at + 4, 4);
        if (length > static_cast<quint32>(bytes.size() - at - 12)) {
            error = QStringLiteral("chunk %1 runs past the end").arg(QString::fromLatin1(type));
            return {};
        }
        if (type == "tEXt" || type == "zTXt" || type == "iTXt") {
            QByteArray text = bytes.mid(at + 8, static_cast<int>(length));
            text.replace('\0', ": ");
            texts << QString::fromLatin1(type) + QStringLiteral(" ") + QString::fromUtf8(text);
        }
        if (type == "IEND")
            break;
        at += 12 + static_cast<int>(length);
    }
    return texts;
}

// Whether a text names an absolute path: a slash after a space, quote, '=', ':' or the
// start, then a folder name and another slash ("/home/...", "/srv/...", "/tmp/...").
bool namesAnAbsolutePath(const QString &text)
{
    static const QRegularExpression absolutePath(QStringLiteral("(^|[\\s\"'=:(])/[A-Za-z0-9._-]+/"));
    return absolutePath.match(text).hasMatch();
}

} // namespace

class TestDocumentation : public QObject {
    Q_OBJECT

private slots:
    void layoutNamesEveryFolderOfApp_data()
    {
        QTest::addColumn<QString>("readme");
        QTest::newRow("README.md") << QStringLiteral("README.md");
        QTest::newRow("README.zh-CN.md") << QStringLiteral("README.zh-CN.md");
    }
    void layoutNamesEveryFolderOfApp()
    {
        QFETCH(QString, readme);
        const QString text = readText(rt::test::sourceDir() + QLatin1Char('/') + readme);
        const QDir app(rt::test::sourceDir() + QStringLiteral("/app"));
        const QStringList folders = app.entryList(QDir::Dirs | QDir::NoDotAndDotDot, QDir::Name);
        qInfo("%d folders under app/", static_cast<int>(folders.size()));
        QVERIFY(folders.size() > 10);
        QStringList missing;
        for (const QString &folder : folders)
            if (!text.contains(QStringLiteral("`app/") + folder + QStringLiteral("/`")))
                missing << folder;
        QVERIFY2(missing.isEmpty(),
            qPrintable(readme + QStringLiteral("'s layout does not name app/") + missing.join(QStringLiteral("/, app/"))
                + QLatin1Char('/')));
    }

    void docsIndexListsEveryPage()
    {
        const QString index = readText(rt::test::sourceDir() + QStringLiteral("/docs/README.md"));
        QStringList missing;
        for (const QString &file : documentationFiles()) {
            if (!file.startsWith(QStringLiteral("docs/")) || file == QStringLiteral("docs/README.md"))
                continue;
            const QString page = file.mid(5);
            if (!index.contains(QStringLiteral("](") + page + QLatin1Char(')')))
                missing << page;
        }
        QVERIFY2(missing.isEmpty(),
            qPrintable(QStringLiteral("docs/README.md does not list ") + missing.join(QStringLiteral(", "))));
    }

    void relativeLinksReachAFile()
    {
        static const QRegularExpression linkPattern(QStringLiteral("\\]\\(([^)\\s]+)\\)"));
        QStringList broken;
        int links = 0;
        for (const QString &file : documentationFiles()) {
            const QString folder = QFileInfo(rt::test::sourceDir() + QLatin1Char('/') + file).absolutePath();
            for (auto m = linkPattern.globalMatch(readText(rt::test::sourceDir() + QLatin1Char('/') + file));
                 m.hasNext();) {
                QString target = m.next().captured(1);
                if (target.contains(QStringLiteral("://")) || target.startsWith(QLatin1Char('#')))
                    continue;
                target = target.section(QLatin1Char('#'), 0, 0);
                ++links;
                if (!QFileInfo::exists(folder + QLatin1Char('/') + target))
                    broken << file + QStringLiteral(": ") + target;
            }
        }
        qInfo("%d relative links checked", links);
        QVERIFY(links > 20);
        QVERIFY2(broken.isEmpty(), qPrintable(QStringLiteral("links to no file:\n") + broken.join(QLatin1Char('\n'))));
    }

    void noPictureCarriesAPathOfAMachine()
    {
        QStringList found;
        int pictures = 0;
        for (const QString &folder : {QStringLiteral("docs"), QStringLiteral("scenes"), QStringLiteral("skyboxes"),
                 QStringLiteral("packaging")}) {
            QDirIterator it(rt::test::sourceDir() + QLatin1Char('/') + folder, {QStringLiteral("*.png")}, QDir::Files,
                QDirIterator::Subdirectories);
            while (it.hasNext()) {
                const QString path = it.next();
                ++pictures;
                QString error;
                const QStringList texts = pngTextChunks(path, error);
                if (!error.isEmpty())
                    found << path + QStringLiteral(": ") + error;
                for (const QString &text : texts)
                    if (namesAnAbsolutePath(text))
                        found << path + QStringLiteral(": ") + text.left(200);
            }
        }
        qInfo("%d PNG files under docs/, scenes/, skyboxes/ and packaging/", pictures);
        QVERIFY(pictures > 10);
        QVERIFY2(found.isEmpty(), qPrintable(found.join(QLatin1Char('\n'))));
    }

    // The PNG check must see a path where one is: a chunk written here is read back and
    // its path found, while a kept view's relative scene path is no machine's.
    void aPathInAPngTextChunkIsFound()
    {
        const QString path = rt::test::outputDir() + QStringLiteral("/with-path.png");
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        const QByteArray text = QByteArrayLiteral("Software\0oiiotool a.png -o /srv/build/b.png");
        QByteArray chunk = QByteArrayLiteral("tEXt") + text;
        const quint32 length = static_cast<quint32>(text.size());
        const char header[] = {'\x89', 'P', 'N', 'G', '\r', '\n', '\x1a', '\n', static_cast<char>(length >> 24),
            static_cast<char>(length >> 16), static_cast<char>(length >> 8), static_cast<char>(length)};
        file.write(header, sizeof header);
        file.write(chunk);
        file.write(QByteArray(4, '\0')); // the CRC is not checked here
        file.write(QByteArray::fromHex("0000000049454e44ae426082"));
        file.close();
        QString error;
        const QStringList texts = pngTextChunks(path, error);
        QVERIFY2(error.isEmpty(), qPrintable(error));
        QCOMPARE(texts.size(), 1);
        QVERIFY(texts.first().contains(QStringLiteral("/srv/build/b.png")));
        QVERIFY(namesAnAbsolutePath(texts.first()));
        QVERIFY(!namesAnAbsolutePath(QStringLiteral("tEXt raytrace:view: {\"scene\": \"scenes/default.json\"}")));
    }
};

QTEST_GUILESS_MAIN(TestDocumentation)
#include "test_documentation.moc"
