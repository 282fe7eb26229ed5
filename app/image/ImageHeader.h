// What an image file says about itself before a single pixel is decoded: its format,
// found from the file's own magic bytes (and checked against its extension), and its
// size and channel count, read from the header by this project's own small parsers.
//
// Why: a decoder allocates what a header claims and reads what a file carries
// (metadata chunks, sub-images) before the caller can ask. A 368-byte PNG whose tEXt
// chunk claims 1.7 GB took OpenImageIO 5 s and 1.9 GB; a 150-byte TIFF claiming
// 4096² × 400 channels took 25 s and 1.1 GB. Both are refused here, in microseconds,
// from the bytes in memory (docs/image-loading.md).
#pragma once

#include <string>
#include <string_view>

namespace rt {

enum class ImageFormat {
    Png,
    Jpeg,
    Bmp,
    Tiff,
    OpenExr,
    RadianceHdr,
    Pnm,
    Targa,
    // Some other format OpenImageIO may read (GIF, WebP, DDS, ...): no header parser of
    // the project's own, so it is decoded only in a bounded child process (BoundedDecode.h).
    Other,
};

// The format's name for messages: "PNG", "JPEG", ...
const char *formatName(ImageFormat format);

// path's extension in lower case, without the dot ("png"); empty when it has none. The
// one rule for what a file's name says about its format, reading and writing.
std::string lowerExtension(const std::string &path);

struct ImageHeader {
    ImageFormat format = ImageFormat::Other;
    // 0 for ImageFormat::Other: unknown until the decoder opens it.
    int width = 0;
    int height = 0;
    int channels = 0;
};

// Reads the header of the file at path whose whole content is bytes. Throws ImageError
// (naming path) when the magic bytes name another format than the extension, or the
// header is truncated, malformed, or claims a size of zero. Checks no limits: the caller
// compares the size with its own.
ImageHeader readImageHeader(const std::string &path, std::string_view bytes);

} // namespace rt
