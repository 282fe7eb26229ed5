// Tests for app/ui/Translations and app/translations/*.ts: every UI string lupdate finds
// in the windows' sources has a Chinese translation, the compiled-in one is the .ts
// file's, and the language follows --lang, then the locale.
#include "ui/Translations.h"

#include <QCoreApplication>
#include <QFile>
#include <QMap>
#include <QProcess>
#include <QTemporaryDir>
#include <QXmlStreamReader>
#include <QtTest>

using namespace rt;

namespace {

// (context, source) -> translation, and whether lupdate marked it unfinished.
struct TsMessage {
    QString translation;
    bool unfinished = false;
};
using TsFile = QMap<QPair<QString, QString>, TsMessage>;

TsFile readTs(const QString &path)
{
    TsFile messages;
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        qFatal("cannot open %s", qPrintable(path));
    QXmlStreamReader xml(&file);
    QString context, source;
    while (!xml.atEnd()) {
        xml.readNext();
        if (!xml.isStartElement())
            continue;
        if (xml.name() == QLatin1String("name"))
            context = xml.readElementText();
        else if (xml.name() == QLatin1String("source"))
            source = xml.readElementText();
        else if (xml.name() == QLatin1String("translation")) {
            TsMessage message;
            message.unfinished = xml.attributes().value(QLatin1String("type")) == QLatin1String("unfinished");
            message.translation = xml.readElementText();
            messages.insert({context, source}, message);
        }
    }
    if (xml.hasError())
        qFatal("%s: %s", qPrintable(path), qPrintable(xml.errorString()));
    return messages;
}

const QString committedTs = QStringLiteral(RT_SOURCE_DIR "/app/translations/raytrace_zh_CN.ts");

} // namespace

class TranslationsTest : public QObject {
    Q_OBJECT
private slots:
    void everyUiStringInTheSourcesHasAChineseTranslation()
    {
        // lupdate over the UI folders (as `--target update_translations` runs it) into a
        // fresh file: what the sources ask to translate today.
        QTemporaryDir dir;
        const QString fresh = dir.filePath(QStringLiteral("fresh_zh_CN.ts"));
        QStringList arguments {QStringLiteral("-I"), QStringLiteral(RT_SOURCE_DIR "/app"), QStringLiteral("-locations"),
            QStringLiteral("none")};
        for (const QString &folder : QStringLiteral(RT_TRANSLATED_DIRS).split(QLatin1Char('|')))
            arguments << folder;
        arguments << QStringLiteral("-ts") << fresh;
        QProcess lupdate;
        lupdate.start(QStringLiteral(RT_LUPDATE), arguments);
        QVERIFY(lupdate.waitForFinished(60000));
        QVERIFY2(lupdate.exitCode() == 0, lupdate.readAllStandardError().constData());
        const TsFile wanted = readTs(fresh);
        const TsFile committed = readTs(committedTs);
        qInfo("%d UI strings in the sources, %d in the committed file", static_cast<int>(wanted.size()),
            static_cast<int>(committed.size()));
        QVERIFY(wanted.size() > 50);
        QStringList missing;
        for (auto it = wanted.begin(); it != wanted.end(); ++it) {
            const auto found = committed.find(it.key());
            if (found == committed.end() || found->unfinished || found->translation.isEmpty())
                missing << it.key().first + QStringLiteral(": ") + it.key().second;
        }
        QVERIFY2(missing.isEmpty(),
            qPrintable(QStringLiteral("untranslated (run --target update_translations, then translate):\n")
                + missing.join(QLatin1Char('\n'))));
    }

    void theCompiledInTranslationIsTheTsFiles()
    {
        QVERIFY(installUiTranslation(QStringLiteral("zh_CN")));
        const TsFile committed = readTs(committedTs);
        for (auto it = committed.begin(); it != committed.end(); ++it) {
            const QString shown = QCoreApplication::translate(
                it.key().first.toUtf8().constData(), it.key().second.toUtf8().constData());
            QCOMPARE(shown, it->translation);
        }
        // The course document's own terms.
        QCOMPARE(QCoreApplication::translate("rt::RayWindow", "ray tracing"), QStringLiteral("光线追踪"));
    }

    void languageIsTheOptionThenTheLocale()
    {
        const QLocale chinese(QLocale::Chinese, QLocale::China);
        const QLocale taiwan(QLocale::Chinese, QLocale::Taiwan);
        const QLocale english(QLocale::English, QLocale::UnitedStates);
        QCOMPARE(chooseUiLanguage("", chinese), QStringLiteral("zh_CN"));
        QCOMPARE(chooseUiLanguage("", taiwan), QStringLiteral("zh_CN"));
        QCOMPARE(chooseUiLanguage("", english), QStringLiteral("en"));
        QCOMPARE(chooseUiLanguage("en", chinese), QStringLiteral("en"));
        QCOMPARE(chooseUiLanguage("zh_CN", english), QStringLiteral("zh_CN"));
        QVERIFY(isUiLanguage(QStringLiteral("zh_CN")));
        QVERIFY(isUiLanguage(QStringLiteral("en")));
        QVERIFY(!isUiLanguage(QStringLiteral("zh")));
        QVERIFY(!isUiLanguage(QStringLiteral("fr")));
    }

    void englishNeedsNoTranslation()
    {
        QVERIFY(installUiTranslation(QStringLiteral("en")));
        QVERIFY(!installUiTranslation(QStringLiteral("fr")));
    }
};

QTEST_GUILESS_MAIN(TranslationsTest)
#include "test_translations.moc"
