#include "image/ImageFile.h"

#include "image/ImageDecoder.h"
#include "image/ImageHeader.h"
#include "image/MetadataStripping.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>

namespace rt {

namespace {

// The whole file, charged to the budget by its size before a byte is read. A file that
// grew since its size was taken reads one byte too many and is refused.
std::string readFileBytes(const std::string &path, ImageBudget &budget)
{
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throw ImageError("cannot read image " + path + ": not a regular file");
    const auto size = std::filesystem::file_size(path, ec);
    if (ec)
        throw ImageError("cannot read image " + path + ": " + ec.message());
    budget.chargeFileBytes(path, static_cast<long long>(size));
    std::ifstream file(path, std::ios::binary);
    if (!file)
        throw ImageError("cannot read image " + path + ": cannot open it");
    std::string bytes(size + 1, '\0');
    file.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (static_cast<std::uintmax_t>(file.gcount()) != size)
        throw ImageError("cannot read image " + path + ": it changed while it was read");
    bytes.resize(size);
    return bytes;
}

// TIFF and OpenEXR readers (libtiff, OpenEXR) follow offsets, directories and parts far
// beyond what the header parser checks, and formats without a parser of the project's
// own are unknown ground: those decode isolated (platform/IsolatedCall.h: on POSIX in a
// child process with bounded memory and time).
// PNG, JPEG, BMP, Radiance, PNM and Targa decoders read only what their checked header
// sizes (and, for PNG and JPEG, the stripped bytes) allow: those decode in this process.
bool decodesIsolated(ImageFormat format)
{
    return format == ImageFormat::Tiff || format == ImageFormat::OpenExr || format == ImageFormat::Other;
}

} // namespace

Image readImage(const std::string &path, ImageBudget &budget)
{
    const std::chrono::milliseconds timeLeft = budget.timeLeft(path);
    const std::string bytes = readFileBytes(path, budget);
    const ImageHeader header = readImageHeader(path, bytes);
    if (header.channels > maxImageChannels)
        throw ImageError("image " + path + " has " + std::to_string(header.channels)
            + " channels, more than the limit of " + std::to_string(maxImageChannels));
    // The file's structure is checked (and its metadata dropped) before its size is
    // charged, so that a damaged file is refused for what is wrong with it.
    const std::string decoderBytes = stripMetadata(path, header.format, bytes);
    if (header.width > 0)
        budget.chargeTexels(path, header.width, header.height);
    const DecodeLimits limits {
        budget.maxSide(), budget.texelsLeft() + static_cast<long long>(header.width) * header.height};
    Image image = decodesIsolated(header.format) ? decodeImageIsolated(path, decoderBytes, header, limits, timeLeft)
                                                 : decodeImage(path, decoderBytes, header, limits);
    if (header.width == 0)
        budget.chargeTexels(path, image.width, image.height);
    return image;
}

Image readImage(const std::string &path, int maxSide)
{
    ImageBudget budget = ImageBudget::forOneImage(maxSide);
    return readImage(path, budget);
}

bool canWriteImageFormat(const std::string &path)
{
    return !lowerExtension(path).empty() && OIIO::ImageOutput::create(path) != nullptr;
}

void writeImage(const std::string &path, const Image &image)
{
    writeImage(path, image, {});
}

void writeImage(const std::string &path, const Image &image, const ImageText &text)
{
    if (image.empty())
        throw ImageError("refusing to write an empty image to " + path);
    configureOpenImageIO();
    const std::string ext = lowerExtension(path);
    const bool keepFloat = ext == "exr" || ext == "hdr" || ext == "tif" || ext == "tiff";
    auto output = OIIO::ImageOutput::create(path);
    if (!output)
        throw ImageError("cannot write image " + path + ": unknown format (" + OIIO::geterror() + ")");
    OIIO::ImageSpec spec(image.width, image.height, 3, keepFloat ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
    for (const auto &[keyword, value] : text)
        spec.attribute(keyword, value);
    if (!output->open(path, spec))
        throw ImageError("cannot write image " + path + ": " + output->geterror());
    bool ok = true;
    if (keepFloat) {
        ok = output->write_image(OIIO::TypeDesc::FLOAT, image.pixels.data());
    } else {
        // The contract: clamp to [0, 1], no gamma; round to nearest 8-bit level.
        std::vector<unsigned char> bytes(image.pixels.size());
        std::transform(image.pixels.begin(), image.pixels.end(), bytes.begin(), [](float v) {
            const float clamped = v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; // NaN maps to 0
            return static_cast<unsigned char>(std::lround(clamped * 255.0f));
        });
        ok = output->write_image(OIIO::TypeDesc::UINT8, bytes.data());
    }
    if (!ok || !output->close())
        throw ImageError("cannot write image " + path + ": " + output->geterror());
}

} // namespace rt
