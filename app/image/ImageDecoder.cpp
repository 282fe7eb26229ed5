#include "image/ImageDecoder.h"

#include "image/ImageFile.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <memory>

namespace rt {

void configureOpenImageIO()
{
    static const bool configured = [] {
        OIIO::attribute("limits:channels", maxImageChannels);
        OIIO::attribute("limits:imagesize_MB", 4096);
        // -1: OpenEXR's pool gets no threads (0 would mean one per core).
        OIIO::attribute("exr_threads", -1);
        // The catalogue of readers is built here, once, rather than in every child.
        (void)OIIO::get_string_attribute("format_list");
        return true;
    }();
    (void)configured;
}

namespace {

[[noreturn]] void refuse(const std::string &path, const std::string &why)
{
    throw ImageError("cannot read image " + path + ": " + why);
}

} // namespace

Image decodeImage(
    const std::string &path, std::string_view bytes, const ImageHeader &header, const DecodeLimits &limits)
{
    configureOpenImageIO();
    // The decoder reads the bytes in memory (already checked, metadata stripped), not the
    // file again, where the format's reader can; the others read the unchanged file.
    OIIO::Filesystem::IOMemReader memory(bytes.data(), bytes.size());
    std::unique_ptr<OIIO::ImageInput> input = OIIO::ImageInput::create(path, false);
    if (!input)
        refuse(path, "no reader for its format (" + OIIO::geterror() + ")");
    if (input->supports("ioproxy"))
        input->set_ioproxy(&memory);
    else if (header.format == ImageFormat::Png || header.format == ImageFormat::Jpeg)
        refuse(path, std::string("the ") + formatName(header.format) + " reader cannot read from memory");
    // One thread: in a forked child the pool's threads of the parent do not exist.
    input->threads(1);
    OIIO::ImageSpec spec;
    if (!input->open(path, spec))
        refuse(path, input->geterror());
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        refuse(path, "it is empty");
    if (header.width > 0 && (spec.width != header.width || spec.height != header.height))
        refuse(path,
            "its decoder reads " + std::to_string(spec.width) + "x" + std::to_string(spec.height)
                + " pixels where its header says " + std::to_string(header.width) + "x"
                + std::to_string(header.height));
    if (spec.nchannels > maxImageChannels)
        refuse(path,
            "it has " + std::to_string(spec.nchannels) + " channels, more than the limit of "
                + std::to_string(maxImageChannels));
    if (spec.width > limits.maxSide || spec.height > limits.maxSide
        || static_cast<long long>(spec.width) * spec.height > limits.maxTexels)
        refuse(path,
            "it is " + std::to_string(spec.width) + "x" + std::to_string(spec.height) + ", over the limit of "
                + std::to_string(limits.maxSide) + " pixels a side or " + std::to_string(limits.maxTexels) + " texels");
    // Only the colour channels are read: a file may carry more. They are read as stored
    // and converted here: asked for floats, OpenImageIO converts through a scratch buffer
    // of up to 64 MB per read, whatever the image's size.
    const int channels = std::min(spec.nchannels, 3);
    const std::size_t values = static_cast<std::size_t>(spec.width) * spec.height * channels;
    const OIIO::TypeDesc stored = spec.format;
    std::vector<unsigned char> native(values * stored.size());
    if (!input->read_image(0, 0, 0, channels, stored, native.data()))
        throw ImageError("cannot decode image " + path + ": " + input->geterror());
    input->close();
    std::vector<float> raw(values);
    if (!OIIO::convert_pixel_values(stored, native.data(), OIIO::TypeDesc::FLOAT, raw.data(), static_cast<int>(values)))
        throw ImageError(
            "cannot decode image " + path + ": its " + std::string(stored.c_str()) + " values do not convert to float");

    Image image(spec.width, spec.height);
    for (std::size_t p = 0, n = static_cast<std::size_t>(spec.width) * spec.height; p < n; ++p) {
        const float *src = &raw[p * channels];
        for (int c = 0; c < 3; ++c)
            image.pixels[p * 3 + c] = channels >= 3 ? src[c] : src[0];
    }
    return image;
}

} // namespace rt
