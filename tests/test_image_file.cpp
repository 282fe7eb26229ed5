// Tests for app/image's files (ImageFile, and what readImage does before decoding:
// ImageHeader, MetadataStripping, ImageBudget, ImageDecoder): round trips, and hostile
// or damaged files refused from their headers, before a pixel or metadata chunk is
// decoded, with one message that names the file.
#include "image/ImageCompare.h"
#include "image/ImageDecoder.h"
#include "image/ImageFile.h"
#include "image/ImageHeader.h"
#include "image/MetadataStripping.h"
#include "image/PngText.h"
#include "support/TestSupport.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

using namespace rt;

namespace {

std::string fileBytes(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return {};
    const QByteArray bytes = file.readAll();
    return std::string(bytes.constData(), static_cast<std::size_t>(bytes.size()));
}

void writeBytes(const QString &path, const std::string &bytes)
{
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    QVERIFY(file.write(bytes.data(), static_cast<qint64>(bytes.size())) == static_cast<qint64>(bytes.size()));
}

// The message readImage refuses path with under budget; empty if it reads.
QString refusal(const QString &path, ImageBudget &budget)
{
    try {
        readImage(path.toStdString(), budget);
    } catch (const ImageError &e) {
        return QString::fromUtf8(e.what());
    }
    return {};
}

QString refusal(const QString &path)
{
    ImageBudget budget = ImageBudget::forOneImage(4096);
    return refusal(path, budget);
}

Image gradient(int width, int height)
{
    Image image(width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            image.set(x, y, {float(x) / float(width), float(y) / float(height), 0.25f});
    return image;
}

// A PNG chunk: length, type, data and a CRC (zero: the chunks these tests add are dropped
// before any decoder could check it).
std::string pngChunk(const std::string &type, const std::string &data)
{
    std::string chunk;
    for (int shift = 24; shift >= 0; shift -= 8)
        chunk.push_back(static_cast<char>((data.size() >> shift) & 0xff));
    return chunk + type + data + std::string(4, '\0');
}

QString regressionFile(const char *name)
{
    return test::testDataDir() + QStringLiteral("/fuzz_regressions/image_loading/") + QLatin1String(name);
}

// What decodeImageIsolated makes of a file's bytes through one runner: the image, or the
// refusal's message (then the image is empty).
struct IsolatedDecodeResult {
    Image image;
    std::string refusal;
    bool decoded = false; // reached the decoder: the header and the metadata were sound
};

IsolatedDecodeResult decodeThrough(const std::string &path, const std::string &bytes, IsolatedRunner run)
{
    IsolatedDecodeResult result;
    try {
        const ImageHeader header = readImageHeader(path, bytes);
        const std::string stripped = stripMetadata(path, header.format, bytes);
        result.decoded = true;
        result.image = decodeImageIsolated(path, stripped, header, {64, 64 * 64}, std::chrono::seconds(20), run);
    } catch (const ImageError &e) {
        result.refusal = e.what();
    }
    return result;
}

} // namespace

class ImageFileTest : public QObject {
    Q_OBJECT

    QTemporaryDir m_scratch;
    QString scratch(const char *name) const { return m_scratch.filePath(QLatin1String(name)); }

private slots:
    void exrRoundTripKeepsFloatsAndTopRowFirst()
    {
        Image a(3, 2);
        a.set(0, 0, {2.5f, -1.0f, 0.125f}); // top-left, out of [0,1] on purpose
        a.set(2, 1, {0.0f, 0.75f, 1.0f});
        const std::string path = scratch("roundtrip.exr").toStdString();
        writeImage(path, a);
        const Image b = readImage(path, 64);
        QCOMPARE(b.width, 3);
        QCOMPARE(b.height, 2);
        QCOMPARE(compareImages(a, b, 0.0).maxAbs, 0.0);
    }

    void pngIsClampedAndQuantisedTo8Bits()
    {
        Image a(2, 1);
        a.set(0, 0, {2.0f, -1.0f, 0.5f});
        const std::string path = scratch("clamped.png").toStdString();
        writeImage(path, a);
        const Image b = readImage(path, 64);
        QCOMPARE(b.at(0, 0).r, 1.0f);
        QCOMPARE(b.at(0, 0).g, 0.0f);
        QVERIFY(std::abs(b.at(0, 0).b - 128.0f / 255.0f) < 1e-6f);
    }

    void unreadableFileThrowsWithItsName()
    {
        const QString message = refusal(QStringLiteral("/nonexistent/face.png"));
        qInfo("%s", qPrintable(message));
        QVERIFY(message.contains(QStringLiteral("/nonexistent/face.png")));
    }

    // Every seed format: the header parser's size is the decoder's (readImage refuses a
    // disagreement), and TIFF and OpenEXR, decoded in a child process, arrive whole.
    void headerOfEveryFormatAgreesWithItsDecoder()
    {
        const QDir seeds(test::sourceDir() + QStringLiteral("/tests/fuzz/seeds/images"));
        int formats = 0;
        for (const QFileInfo &info : seeds.entryInfoList(QDir::Files, QDir::Name)) {
            const std::string bytes = fileBytes(info.filePath());
            const ImageHeader header = readImageHeader(info.filePath().toStdString(), bytes);
            const Image image = readImage(info.filePath().toStdString(), 64);
            qInfo("%s: %s %dx%d, %d channels", qPrintable(info.fileName()), formatName(header.format), header.width,
                header.height, header.channels);
            QVERIFY(header.format != ImageFormat::Other);
            QCOMPARE(image.width, header.width);
            QCOMPARE(image.height, header.height);
            ++formats;
        }
        QVERIFY(formats >= 9);
    }

    void tiffAndExrFromAChildProcessEqualTheWrittenPixels()
    {
        const Image written = gradient(17, 9);
        for (const char *name : {"gradient.tif", "gradient.exr"}) {
            writeImage(scratch(name).toStdString(), written);
            const ImageDifference d = compareImages(readImage(scratch(name).toStdString(), 64), written, 0.0);
            qInfo("%s: %s", name, d.summary().c_str());
            QCOMPARE(d.maxAbs, 0.0);
        }
    }

    // The fallback where there are no child processes (platform::runInThisProcess) must be
    // the same loader: for TIFF and OpenEXR files, whole and damaged (cut short, bytes
    // overwritten), the same pixels or the same refusal as the child process. Not
    // compared: what only a child's limits stop (a decoder's runaway allocation or time).
    void inProcessFallbackDecodesAndRefusesAsTheIsolatedDecode()
    {
        writeImage(scratch("whole.tif").toStdString(), gradient(17, 9));
        writeImage(scratch("whole.exr").toStdString(), gradient(17, 9));
        int decoded = 0;
        int refused = 0;
        for (const char *name : {"whole.tif", "whole.exr"}) {
            const std::string whole = fileBytes(scratch(name));
            std::vector<std::string> variants {whole};
            for (const std::size_t keep : {whole.size() / 4, whole.size() / 2, whole.size() * 3 / 4, whole.size() - 1})
                variants.push_back(whole.substr(0, keep));
            for (std::size_t at = 8; at < whole.size(); at += whole.size() / 7) {
                std::string overwritten = whole;
                for (std::size_t i = at; i < std::min(at + 6, overwritten.size()); ++i)
                    overwritten[i] = static_cast<char>(0xff);
                variants.push_back(overwritten);
            }
            for (std::size_t i = 0; i < variants.size(); ++i) {
                const std::string path = scratch(name).toStdString();
                const IsolatedDecodeResult child = decodeThrough(path, variants[i], platform::runIsolated);
                const IsolatedDecodeResult here = decodeThrough(path, variants[i], platform::runInThisProcess);
                qInfo("%s variant %zu: %s", name, i, child.refusal.empty() ? "decoded" : child.refusal.c_str());
                QCOMPARE(here.decoded, child.decoded);
                QCOMPARE(here.refusal, child.refusal);
                QCOMPARE(here.image.width, child.image.width);
                QCOMPARE(here.image.height, child.image.height);
                if (child.refusal.empty())
                    QCOMPARE(compareImages(here.image, child.image, 0.0).maxAbs, 0.0);
                if (child.decoded)
                    ++(child.refusal.empty() ? decoded : refused);
            }
        }
        qInfo("%d files decoded and %d refused by their decoders alike", decoded, refused);
        QVERIFY(decoded >= 2);
        QVERIFY(refused >= 4);
    }

    // The 368-byte PNG that took OpenImageIO 5 s and 1.9 GB: its tEXt chunk claims 1.7 GB.
    void pngKeepsItsTextForReadPngText()
    {
        // A screenshot's kept view: written through OpenImageIO, read back chunk by chunk.
        QTemporaryDir dir;
        const std::string path = dir.filePath(QStringLiteral("text.png")).toStdString();
        const std::string json = R"({"camera": {"fov_y": 45.5, "position": [1e-17, 2, 3]}})";
        writeImage(path, Image(4, 3), {{"raytrace:view", json}});
        QVERIFY(isPngFile(path));
        QCOMPARE(readPngText(path, "raytrace:view"), std::optional<std::string>(json));
        QCOMPARE(readPngText(path, "raytrace:other"), std::optional<std::string>());
        QCOMPARE(readImage(path, 16).width, 4); // the pixels read as before

        // Cut inside a chunk: refused with the file's name, not read past the end.
        QFile file(QString::fromStdString(path));
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QByteArray bytes = file.readAll();
        file.close();
        const std::string cut = dir.filePath(QStringLiteral("cut.png")).toStdString();
        QFile out(QString::fromStdString(cut));
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(bytes.left(bytes.indexOf("tEXt") + 10));
        out.close();
        try {
            readPngText(cut, "raytrace:view");
            QFAIL("a cut PNG was read");
        } catch (const ImageError &e) {
            QVERIFY2(QString::fromUtf8(e.what()).contains(QStringLiteral("cut.png")), e.what());
        }
        // The tEXt chunk that claims 1.7 GB in a 368-byte file.
        QVERIFY_EXCEPTION_THROWN(
            readPngText(regressionFile("png-text-chunk-claims-1.7-GB.png").toStdString(), "raytrace:view"), ImageError);
    }

    void pngChunkPastTheEndOfTheFileIsRefusedBeforeDecoding()
    {
        const QString message = refusal(regressionFile("png-text-chunk-claims-1.7-GB.png"));
        qInfo("%s", qPrintable(message));
        QVERIFY(message.contains(QStringLiteral("png-text-chunk-claims-1.7-GB.png")));
        QVERIFY(message.contains(QStringLiteral("damaged PNG")));
        QVERIFY(message.contains(QStringLiteral("past the end")));
    }

    // The 150-byte TIFF that claims 4096² pixels of 400 channels.
    void tiffClaimingHundredsOfChannelsIsRefusedFromItsHeader()
    {
        const QString message = refusal(regressionFile("tiff-4096x4096-400-channels.tif"));
        qInfo("%s", qPrintable(message));
        QVERIFY(message.contains(QStringLiteral("400 channels")));
    }

    // A 25-byte GIF (a fuzzer's find) whose decoder asks for 327 MB: it decodes in a
    // child process under a memory limit, which ends only the child.
    void decoderOverItsMemoryLimitEndsOnlyItsChildProcess()
    {
        ImageBudget budget = ImageBudget::forOneImage(64);
        const QString message = refusal(regressionFile("gif-decoder-allocates-327-MB.gif"), budget);
        qInfo("%s", qPrintable(message));
        QVERIFY(message.contains(QStringLiteral("gif-decoder-allocates-327-MB.gif")));
        // Where allocations over the limit throw, the child says so; under AddressSanitizer
        // (the CI's sanitizer build) the refused allocation ends the child instead.
        QVERIFY(message.contains(QStringLiteral("its decoder asked for more than the"))
            || message.contains(QStringLiteral("the decoder ran out of its memory")));
    }

    void formatOtherThanTheExtensionSaysIsRefused()
    {
        writeImage(scratch("really.png").toStdString(), gradient(4, 4));
        QVERIFY(QFile::copy(scratch("really.png"), scratch("named.jpg")));
        const QString message = refusal(scratch("named.jpg"));
        qInfo("%s", qPrintable(message));
        QVERIFY(message.contains(QStringLiteral("is a PNG file, but its name says JPEG")));
    }

    void truncatedHeaderIsRefused()
    {
        const std::string png = fileBytes(regressionFile("png-text-chunk-claims-1.7-GB.png"));
        writeBytes(scratch("short.png"), png.substr(0, 20));
        const QString message = refusal(scratch("short.png"));
        qInfo("%s", qPrintable(message));
        QVERIFY(message.contains(QStringLiteral("truncated")));
    }

    // Text, EXIF and other ancillary chunks never reach the decoder: a PNG with a large
    // text chunk reads the same pixels as without, and the stripped bytes hold no text.
    void metadataChunksAreDroppedBeforeDecoding()
    {
        const Image written = gradient(8, 8);
        writeImage(scratch("plain.png").toStdString(), written);
        const std::string plain = fileBytes(scratch("plain.png"));
        const std::string text = pngChunk("tEXt", "Comment" + std::string(1, '\0') + std::string(1 << 20, 'x'));
        const std::string withText = plain.substr(0, 33) + text + plain.substr(33); // after IHDR
        writeBytes(scratch("with-text.png"), withText);

        const std::string stripped = stripMetadata("with-text.png", ImageFormat::Png, withText);
        QVERIFY(stripped.find("tEXt") == std::string::npos);
        QCOMPARE(stripped.size(), stripMetadata("plain.png", ImageFormat::Png, plain).size());
        const ImageDifference d = compareImages(readImage(scratch("with-text.png").toStdString(), 64),
            readImage(scratch("plain.png").toStdString(), 64), 0.0);
        QCOMPARE(d.maxAbs, 0.0);
    }

    void texelsOverTheBudgetOfAllImagesAreRefusedFromTheHeader()
    {
        writeImage(scratch("a.png").toStdString(), gradient(8, 8));
        writeImage(scratch("b.png").toStdString(), gradient(8, 8));
        ImageBudget budget({4096, 100, 1 << 20, std::chrono::milliseconds(10000)});
        QVERIFY(refusal(scratch("a.png"), budget).isEmpty());
        const QString message = refusal(scratch("b.png"), budget);
        qInfo("%s", qPrintable(message));
        QVERIFY(message.contains(QStringLiteral("b.png")));
        QVERIFY(message.contains(QStringLiteral("with the 64 texels decoded before it")));
        QVERIFY(message.contains(QStringLiteral("budget of 100 texels")));
    }

    void fileBytesOverTheBudgetAreRefusedBeforeReading()
    {
        writeImage(scratch("c.png").toStdString(), gradient(8, 8));
        ImageBudget budget({4096, 1 << 20, 10, std::chrono::milliseconds(10000)});
        const QString message = refusal(scratch("c.png"), budget);
        qInfo("%s", qPrintable(message));
        QVERIFY(message.contains(QStringLiteral("over the budget of 10 bytes of image files")));
    }

    void spentTimeBudgetRefusesTheNextImage()
    {
        writeImage(scratch("d.png").toStdString(), gradient(8, 8));
        ImageBudget budget({4096, 1 << 20, 1 << 20, std::chrono::milliseconds(0)});
        const QString message = refusal(scratch("d.png"), budget);
        qInfo("%s", qPrintable(message));
        QVERIFY(message.contains(QStringLiteral("took longer than the budget of 0 ms")));
    }
};

QTEST_GUILESS_MAIN(ImageFileTest)
#include "test_image_file.moc"
