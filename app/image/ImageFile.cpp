#include "image/ImageFile.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <filesystem>
#include <memory>

namespace rt {

namespace {

std::string lowerExtension(const std::string &path)
{
    std::string ext = std::filesystem::path(path).extension().string();
    if (!ext.empty())
        ext.erase(0, 1); // the dot
    std::transform(
        ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

} // namespace

Image readImage(const std::string &path, int maxSide)
{
    auto input = OIIO::ImageInput::open(path);
    if (!input)
        throw ImageError("cannot read image " + path + ": " + OIIO::geterror());
    const OIIO::ImageSpec &spec = input->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        throw ImageError("image " + path + " is empty");
    if (spec.width > maxSide || spec.height > maxSide)
        throw ImageError("image " + path + " is " + std::to_string(spec.width) + "x" + std::to_string(spec.height)
            + ", larger than the limit of " + std::to_string(maxSide) + " pixels a side");
    // Only the colour channels are read: a hostile file may claim hundreds of channels,
    // and reading them all would allocate gigabytes for a picture of at most 4096².
    const int channels = std::min(spec.nchannels, 3);
    std::vector<float> raw(static_cast<std::size_t>(spec.width) * spec.height * channels);
    if (!input->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, raw.data()))
        throw ImageError("cannot decode image " + path + ": " + input->geterror());
    input->close();

    Image image(spec.width, spec.height);
    for (std::size_t p = 0, n = static_cast<std::size_t>(spec.width) * spec.height; p < n; ++p) {
        const float *src = &raw[p * channels];
        for (int c = 0; c < 3; ++c)
            image.pixels[p * 3 + c] = channels >= 3 ? src[c] : src[0];
    }
    return image;
}

bool canWriteImageFormat(const std::string &path)
{
    return !lowerExtension(path).empty() && OIIO::ImageOutput::create(path) != nullptr;
}

void writeImage(const std::string &path, const Image &image)
{
    if (image.empty())
        throw ImageError("refusing to write an empty image to " + path);
    const std::string ext = lowerExtension(path);
    const bool keepFloat = ext == "exr" || ext == "hdr" || ext == "tif" || ext == "tiff";
    auto output = OIIO::ImageOutput::create(path);
    if (!output)
        throw ImageError("cannot write image " + path + ": unknown format (" + OIIO::geterror() + ")");
    OIIO::ImageSpec spec(image.width, image.height, 3, keepFloat ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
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
            return static_cast<unsigned char>(clamped * 255.0f + 0.5f);
        });
        ok = output->write_image(OIIO::TypeDesc::UINT8, bytes.data());
    }
    if (!ok || !output->close())
        throw ImageError("cannot write image " + path + ": " + output->geterror());
}

} // namespace rt
