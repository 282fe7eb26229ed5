#include "image/MetadataStripping.h"

#include "image/ImageFile.h"

#include <cstdint>

namespace rt {

namespace {

std::uint32_t bigEndian32(std::string_view bytes, std::size_t at)
{
    std::uint32_t value = 0;
    for (std::size_t i = 0; i < 4; ++i)
        value = value << 8 | static_cast<unsigned char>(bytes[at + i]);
    return value;
}

std::string pngPixelChunks(const std::string &path, std::string_view bytes)
{
    constexpr std::size_t signature = 8, lengthTypeAndCrc = 12;
    std::string kept(bytes.substr(0, signature));
    for (std::size_t at = signature;;) {
        if (bytes.size() - at < lengthTypeAndCrc)
            throw ImageError("image " + path + ": damaged PNG: it ends inside a chunk header at byte "
                + std::to_string(at) + " (no IEND)");
        const std::uint32_t length = bigEndian32(bytes, at);
        const std::string_view type = bytes.substr(at + 4, 4);
        if (length > bytes.size() - at - lengthTypeAndCrc)
            throw ImageError("image " + path + ": damaged PNG: its " + std::string(type) + " chunk at byte "
                + std::to_string(at) + " claims " + std::to_string(length) + " bytes, past the end of the "
                + std::to_string(bytes.size()) + "-byte file");
        const std::size_t chunk = lengthTypeAndCrc + length;
        if (type == "IHDR" || type == "PLTE" || type == "tRNS" || type == "IDAT" || type == "IEND")
            kept.append(bytes.substr(at, chunk));
        if (type == "IEND")
            return kept;
        at += chunk;
    }
}

bool isDroppedJpegSegment(unsigned marker)
{
    // APP1 (EXIF, XMP) .. APP13 (Photoshop), APP15, and comments.
    return (marker >= 0xe1 && marker <= 0xed) || marker == 0xef || marker == 0xfe;
}

std::string jpegWithoutMetadata(const std::string &path, std::string_view bytes)
{
    std::string kept(bytes.substr(0, 2)); // SOI
    for (std::size_t at = 2;;) {
        if (bytes.size() - at < 4)
            throw ImageError("image " + path + ": damaged JPEG: it ends before its image data");
        const unsigned marker = static_cast<unsigned char>(bytes[at + 1]);
        if (static_cast<unsigned char>(bytes[at]) == 0xff && marker == 0xff) { // a fill byte
            kept.push_back(bytes[at]);
            ++at;
            continue;
        }
        const std::size_t length
            = std::size_t(static_cast<unsigned char>(bytes[at + 2])) << 8 | static_cast<unsigned char>(bytes[at + 3]);
        if (static_cast<unsigned char>(bytes[at]) != 0xff || length < 2 || length > bytes.size() - at - 2)
            throw ImageError("image " + path + ": damaged JPEG: a segment at byte " + std::to_string(at)
                + " runs past the end of the file");
        // From the start of the first scan on, everything is kept as it is.
        if (marker == 0xda) {
            kept.append(bytes.substr(at));
            return kept;
        }
        if (!isDroppedJpegSegment(marker))
            kept.append(bytes.substr(at, 2 + length));
        at += 2 + length;
    }
}

} // namespace

std::string stripMetadata(const std::string &path, ImageFormat format, std::string_view bytes)
{
    switch (format) {
    case ImageFormat::Png:
        return pngPixelChunks(path, bytes);
    case ImageFormat::Jpeg:
        return jpegWithoutMetadata(path, bytes);
    default:
        return std::string(bytes);
    }
}

} // namespace rt
