#include "support/TestSupport.h"

#include "image/ImageCompare.h"
#include "image/ImageFile.h"

#include <QDir>

namespace rt::test {

QString sourceDir() { return QStringLiteral(RT_SOURCE_DIR); }
QString scenesDir() { return sourceDir() + QStringLiteral("/scenes"); }
QString testDataDir() { return sourceDir() + QStringLiteral("/tests/data"); }

QString outputDir()
{
    const QString name = qEnvironmentVariable("RT_TEST_NAME", QStringLiteral("test"));
    const QString dir = QStringLiteral(RT_TEST_OUTPUT_DIR) + QLatin1Char('/') + name;
    QDir().mkpath(dir);
    return dir;
}

QString saveFailedComparison(const QString &name, const Image &rendered, const Image &expected)
{
    const QString base = outputDir() + QLatin1Char('/') + name;
    writeImage((base + QStringLiteral("-rendered.exr")).toStdString(), rendered);
    writeImage((base + QStringLiteral("-expected.exr")).toStdString(), expected);
    if (rendered.width == expected.width && rendered.height == expected.height)
        writeImage((base + QStringLiteral("-difference.png")).toStdString(), differenceImage(rendered, expected, 10.0f));
    return outputDir();
}

}  // namespace rt::test
