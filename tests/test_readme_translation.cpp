// README.zh-CN.md is a translation of README.md, section for section: both have the same
// headings (level by level), and each section has the same code blocks (their comments
// may be translated), the same inline code (commands, options, paths), the same pictures
// and as many table rows. A change to one README without the other fails here.
#include "support/TestSupport.h"

#include <QFile>
#include <QRegularExpression>
#include <QtTest>

namespace {

// One heading and what follows it up to the next heading.
struct Section {
    int level = 0;
    QString heading;
    QStringList codeBlocks; // fenced blocks, each line without its trailing # comment
    QStringList inlineCode; // every `span` outside code blocks, sorted
    QStringList pictures; // the targets of ![..](target), in order
    int tableRows = 0; // lines that start with |
};

// A code line as a translation must keep it: a trailing "# comment" is prose and may be
// translated, the command before it may not.
QString withoutComment(const QString &line)
{
    const int hash = line.indexOf(QStringLiteral(" #"));
    return (hash < 0 ? line : line.left(hash)).trimmed();
}

QList<Section> sectionsOf(const QString &markdown)
{
    static const QRegularExpression headingPattern(QStringLiteral("^(#{1,6}) (.*)$"));
    static const QRegularExpression codeSpanPattern(QStringLiteral("`([^`]+)`"));
    static const QRegularExpression picturePattern(QStringLiteral("!\\[[^\\]]*\\]\\(([^)]+)\\)"));
    QList<Section> sections;
    bool inFence = false;
    QString fence;
    for (const QString &line : markdown.split(QLatin1Char('\n'))) {
        if (line.startsWith(QStringLiteral("```"))) {
            if (inFence) {
                sections.last().codeBlocks << fence;
                fence.clear();
            }
            inFence = !inFence;
            continue;
        }
        if (inFence) {
            fence += withoutComment(line) + QLatin1Char('\n');
            continue;
        }
        const QRegularExpressionMatch heading = headingPattern.match(line);
        if (heading.hasMatch()) {
            sections.append(Section {});
            sections.last().level = heading.captured(1).size();
            sections.last().heading = heading.captured(2);
            continue;
        }
        if (sections.isEmpty())
            sections.append(Section {});
        Section &section = sections.last();
        for (auto m = codeSpanPattern.globalMatch(line); m.hasNext();)
            section.inlineCode << m.next().captured(1);
        for (auto m = picturePattern.globalMatch(line); m.hasNext();)
            section.pictures << m.next().captured(1);
        if (line.startsWith(QLatin1Char('|')))
            ++section.tableRows;
    }
    for (Section &section : sections)
        section.inlineCode.sort();
    return sections;
}

// Where the translation differs from the original, in words; empty when it keeps step.
QString differences(const QList<Section> &english, const QList<Section> &chinese)
{
    if (english.size() != chinese.size())
        return QStringLiteral("%1 sections in README.md, %2 in README.zh-CN.md")
            .arg(english.size())
            .arg(chinese.size());
    QStringList found;
    for (int i = 0; i < english.size(); ++i) {
        const Section &en = english[i], &zh = chinese[i];
        const QString where = QStringLiteral("section %1 (\"%2\" / \"%3\")").arg(i).arg(en.heading, zh.heading);
        if (en.level != zh.level)
            found << where + QStringLiteral(": heading level %1 against %2").arg(en.level).arg(zh.level);
        if (en.codeBlocks != zh.codeBlocks)
            found << where + QStringLiteral(": code blocks differ:\n") + en.codeBlocks.join(QStringLiteral("---\n"))
                    + QStringLiteral("against\n") + zh.codeBlocks.join(QStringLiteral("---\n"));
        if (en.inlineCode != zh.inlineCode) {
            QStringList onlyEnglish, onlyChinese;
            for (const QString &span : en.inlineCode)
                if (!zh.inlineCode.contains(span))
                    onlyEnglish << span;
            for (const QString &span : zh.inlineCode)
                if (!en.inlineCode.contains(span))
                    onlyChinese << span;
            found << where
                    + QStringLiteral(
                        ": inline code differs (%1 against %2 spans); only in English: %3; only in Chinese: %4")
                          .arg(en.inlineCode.size())
                          .arg(zh.inlineCode.size())
                          .arg(onlyEnglish.join(QStringLiteral(", ")), onlyChinese.join(QStringLiteral(", ")));
        }
        if (en.pictures != zh.pictures)
            found << where + QStringLiteral(": pictures ") + en.pictures.join(QStringLiteral(", "))
                    + QStringLiteral(" against ") + zh.pictures.join(QStringLiteral(", "));
        if (en.tableRows != zh.tableRows)
            found << where + QStringLiteral(": %1 table rows against %2").arg(en.tableRows).arg(zh.tableRows);
    }
    return found.join(QLatin1Char('\n'));
}

QString readText(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        qFatal("cannot read %s", qPrintable(path));
    return QString::fromUtf8(file.readAll());
}

} // namespace

class TestReadmeTranslation : public QObject {
    Q_OBJECT

    QString m_english, m_chinese;

private slots:
    void initTestCase()
    {
        m_english = readText(rt::test::sourceDir() + QStringLiteral("/README.md"));
        m_chinese = readText(rt::test::sourceDir() + QStringLiteral("/README.zh-CN.md"));
    }

    void chineseReadmeKeepsStepWithTheEnglishOne()
    {
        const QList<Section> english = sectionsOf(m_english), chinese = sectionsOf(m_chinese);
        int codeBlocks = 0, inlineCode = 0;
        for (const Section &section : english) {
            codeBlocks += static_cast<int>(section.codeBlocks.size());
            inlineCode += static_cast<int>(section.inlineCode.size());
        }
        qInfo("README.md: %d sections, %d code blocks, %d inline code spans", static_cast<int>(english.size()),
            codeBlocks, inlineCode);
        QVERIFY(english.size() > 5);
        const QString found = differences(english, chinese);
        QVERIFY2(found.isEmpty(), qPrintable(found));
    }

    // The comparison itself must be able to fail: the Chinese README with one section cut
    // out, one command changed, or one table row dropped no longer keeps step.
    void aSectionLeftOutIsCaught()
    {
        const int start = m_chinese.indexOf(QStringLiteral("\n## "));
        const int next = m_chinese.indexOf(QStringLiteral("\n## "), start + 1);
        QVERIFY(start > 0 && next > start);
        const QString cut = m_chinese.left(start) + m_chinese.mid(next);
        QVERIFY(!differences(sectionsOf(m_english), sectionsOf(cut)).isEmpty());
    }
    void aChangedCommandIsCaught()
    {
        QString changed = m_chinese;
        changed.replace(QStringLiteral("`raytrace --bench --mesh`"), QStringLiteral("`raytrace --bench --meshes`"));
        QVERIFY(changed != m_chinese);
        QVERIFY(!differences(sectionsOf(m_english), sectionsOf(changed)).isEmpty());
    }
    void aMissingTableRowIsCaught()
    {
        QString changed = m_chinese;
        const int row = changed.indexOf(QStringLiteral("\n| F5 / F6 / F7 / F8 |"));
        QVERIFY(row > 0);
        changed.remove(row, changed.indexOf(QLatin1Char('\n'), row + 1) - row);
        QVERIFY(!differences(sectionsOf(m_english), sectionsOf(changed)).isEmpty());
    }
};

QTEST_GUILESS_MAIN(TestReadmeTranslation)
#include "test_readme_translation.moc"
