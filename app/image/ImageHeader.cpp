#include "image/ImageHeader.h"

#include "image/ImageFile.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>

using namespace std::string_view_literals;

namespace rt {

namespace {

[[noreturn]] void refuse(const std::string &path, const std::string &why)
{
    throw ImageError("image " + path + ": " + why);
}

// Bounds-checked reads of the header's integers; a read past the end is a truncated file.
class HeaderBytes {
public:
    HeaderBytes(const std::string &path, std::string_view bytes)
        : m_path(path)
        , m_bytes(bytes)
    {
    }

    std::size_t size() const { return m_bytes.size(); }
    std::uint32_t byte(std::size_t at) const
    {
        need(at, 1);
        return static_cast<unsigned char>(m_bytes[at]);
    }
    std::uint32_t u16le(std::size_t at) const { return byte(at) | byte(at + 1) << 8; }
    std::uint32_t u16be(std::size_t at) const { return byte(at) << 8 | byte(at + 1); }
    std::uint32_t u32le(std::size_t at) const { return u16le(at) | u16le(at + 2) << 16; }
    std::uint32_t u32be(std::size_t at) const { return u16be(at) << 16 | u16be(at + 2); }
    std::int32_t i32le(std::size_t at) const { return static_cast<std::int32_t>(u32le(at)); }
    std::string_view text(std::size_t at, std::size_t count) const
    {
        need(at, count);
        return m_bytes.substr(at, count);
    }
    // The NUL-terminated string at at (without the NUL).
    std::string_view cString(std::size_t at) const
    {
        const std::size_t end = m_bytes.find('\0', at);
        if (at >= m_bytes.size() || end == std::string_view::npos)
            refuse(m_path, "the header is truncated");
        return m_bytes.substr(at, end - at);
    }
    [[noreturn]] void fail(const std::string &why) const { refuse(m_path, why); }

private:
    void need(std::size_t at, std::size_t count) const
    {
        if (at > m_bytes.size() || count > m_bytes.size() - at)
            refuse(m_path, "the header is truncated");
    }

    const std::string &m_path;
    std::string_view m_bytes;
};

std::optional<ImageFormat> formatOfMagic(std::string_view bytes)
{
    const auto startsWith = [&](std::string_view magic) { return bytes.substr(0, magic.size()) == magic; };
    if (startsWith("\x89PNG\r\n\x1a\n"sv))
        return ImageFormat::Png;
    if (startsWith("\xff\xd8\xff"sv))
        return ImageFormat::Jpeg;
    if (startsWith("BM"sv))
        return ImageFormat::Bmp;
    if (startsWith("II*\0"sv) || startsWith("MM\0*"sv))
        return ImageFormat::Tiff;
    if (startsWith("v/1\x01"sv))
        return ImageFormat::OpenExr;
    if (startsWith("#?RADIANCE"sv) || startsWith("#?RGBE"sv))
        return ImageFormat::RadianceHdr;
    if (bytes.size() >= 2 && bytes[0] == 'P' && bytes[1] >= '1' && bytes[1] <= '6')
        return ImageFormat::Pnm;
    return std::nullopt;
}

std::optional<ImageFormat> formatOfExtension(const std::string &path)
{
    static const std::map<std::string, ImageFormat> formats = {
        {"png", ImageFormat::Png},
        {"jpg", ImageFormat::Jpeg},
        {"jpeg", ImageFormat::Jpeg},
        {"jpe", ImageFormat::Jpeg},
        {"jfif", ImageFormat::Jpeg},
        {"bmp", ImageFormat::Bmp},
        {"dib", ImageFormat::Bmp},
        {"tif", ImageFormat::Tiff},
        {"tiff", ImageFormat::Tiff},
        {"exr", ImageFormat::OpenExr},
        {"hdr", ImageFormat::RadianceHdr},
        {"rgbe", ImageFormat::RadianceHdr},
        {"ppm", ImageFormat::Pnm},
        {"pgm", ImageFormat::Pnm},
        {"pbm", ImageFormat::Pnm},
        {"pnm", ImageFormat::Pnm},
        {"tga", ImageFormat::Targa},
        {"tpic", ImageFormat::Targa},
    };
    const auto it = formats.find(lowerExtension(path));
    return it == formats.end() ? std::nullopt : std::optional(it->second);
}

int checkedSide(const HeaderBytes &h, std::int64_t side, const char *what)
{
    if (side <= 0)
        h.fail(std::string("the header gives a ") + what + " of " + std::to_string(side));
    if (side > 1 << 30)
        h.fail(std::string("the header gives a ") + what + " of " + std::to_string(side) + " pixels");
    return static_cast<int>(side);
}

ImageHeader pngHeader(const HeaderBytes &h)
{
    // IHDR must be the first chunk: length 13, then width, height, bit depth, colour type.
    if (h.u32be(8) != 13 || h.text(12, 4) != "IHDR")
        h.fail("not a valid PNG: the first chunk is not IHDR");
    ImageHeader header {
        ImageFormat::Png, checkedSide(h, h.u32be(16), "width"), checkedSide(h, h.u32be(20), "height"), 0};
    // Channels by colour type: 0 grey, 2 RGB, 3 palette (expanded to RGB), 4 grey and
    // alpha, 6 RGBA.
    switch (h.byte(25)) {
    case 0:
        header.channels = 1;
        break;
    case 2:
    case 3:
        header.channels = 3;
        break;
    case 4:
        header.channels = 2;
        break;
    case 6:
        header.channels = 4;
        break;
    default:
        h.fail("not a valid PNG: colour type " + std::to_string(h.byte(25)));
    }
    return header;
}

bool isJpegFrameMarker(std::uint32_t marker)
{
    // SOF0..SOF15 except DHT (C4), JPG (C8) and DAC (CC).
    return marker >= 0xc0 && marker <= 0xcf && marker != 0xc4 && marker != 0xc8 && marker != 0xcc;
}

ImageHeader jpegHeader(const HeaderBytes &h)
{
    // Segments after SOI: FF, marker, big-endian length (counting itself), up to the frame.
    std::size_t at = 2;
    for (;;) {
        if (h.byte(at) != 0xff)
            h.fail("not a valid JPEG: no marker at byte " + std::to_string(at));
        const std::uint32_t marker = h.byte(at + 1);
        if (marker == 0xff) { // fill byte
            ++at;
            continue;
        }
        if (marker == 0xd9 || marker == 0xda)
            h.fail("not a valid JPEG: no frame header before the image data");
        const std::uint32_t length = h.u16be(at + 2);
        if (length < 2)
            h.fail("not a valid JPEG: a segment of length " + std::to_string(length));
        if (isJpegFrameMarker(marker)) {
            // Frame: precision, height, width, component count.
            const int components = static_cast<int>(h.byte(at + 9));
            if (components != 1 && components != 3 && components != 4)
                h.fail("not a valid JPEG: " + std::to_string(components) + " components");
            return {ImageFormat::Jpeg, checkedSide(h, h.u16be(at + 7), "width"),
                checkedSide(h, h.u16be(at + 5), "height"), components};
        }
        at += 2 + length;
    }
}

ImageHeader bmpHeader(const HeaderBytes &h)
{
    const std::uint32_t infoSize = h.u32le(14);
    if (infoSize == 12) // OS/2 BITMAPCOREHEADER: 16-bit sides
        return {ImageFormat::Bmp, checkedSide(h, h.u16le(18), "width"), checkedSide(h, h.u16le(20), "height"), 3};
    if (infoSize < 40)
        h.fail("not a valid BMP: an info header of " + std::to_string(infoSize) + " bytes");
    // A negative height means rows stored top first.
    const std::int64_t height = h.i32le(22);
    const int bitsPerPixel = static_cast<int>(h.u16le(28));
    return {ImageFormat::Bmp, checkedSide(h, h.i32le(18), "width"),
        checkedSide(h, height < 0 ? -height : height, "height"), bitsPerPixel == 32 ? 4 : 3};
}

ImageHeader tiffHeader(const HeaderBytes &h)
{
    // The first image file directory: a count, then 12-byte entries (tag, type, count, value).
    const bool little = h.byte(0) == 'I';
    const auto u16 = [&](std::size_t at) { return little ? h.u16le(at) : h.u16be(at); };
    const auto u32 = [&](std::size_t at) { return little ? h.u32le(at) : h.u32be(at); };
    const std::size_t directory = u32(4);
    const std::uint32_t entries = u16(directory);
    std::int64_t width = 0, height = 0, samples = 1;
    for (std::uint32_t e = 0; e < entries; ++e) {
        const std::size_t entry = directory + 2 + 12 * std::size_t(e);
        const std::uint32_t tag = u16(entry), type = u16(entry + 2);
        // A SHORT value sits in the first two bytes of the value field, a LONG fills it.
        const std::int64_t value = type == 3 ? u16(entry + 8) : type == 4 ? u32(entry + 8) : -1;
        if (tag == 256)
            width = value;
        else if (tag == 257)
            height = value;
        else if (tag == 277)
            samples = value;
    }
    if (samples <= 0 || samples > 1 << 16)
        h.fail("not a valid TIFF: " + std::to_string(samples) + " samples per pixel");
    return {ImageFormat::Tiff, checkedSide(h, width, "width"), checkedSide(h, height, "height"), int(samples)};
}

ImageHeader exrHeader(const HeaderBytes &h)
{
    // After magic and version: attributes (name, type name, size, value) up to an empty name.
    std::size_t at = 8;
    std::int64_t width = 0, height = 0;
    int channels = 0;
    for (;;) {
        const std::string_view name = h.cString(at);
        if (name.empty())
            break;
        const std::string_view type = h.cString(at + name.size() + 1);
        const std::size_t value = at + name.size() + type.size() + 2 + 4;
        const std::uint32_t size = h.u32le(value - 4);
        h.text(value, size); // the whole value is in the file
        if (name == "dataWindow" && type == "box2i" && size == 16) {
            width = std::int64_t(h.i32le(value + 8)) - h.i32le(value) + 1;
            height = std::int64_t(h.i32le(value + 12)) - h.i32le(value + 4) + 1;
        } else if (name == "channels" && type == "chlist") {
            // Each channel: its name, then 16 bytes (pixel type, linear, reserved, sampling).
            for (std::size_t c = value; c < value + size && h.byte(c) != 0; ++channels)
                c += h.cString(c).size() + 1 + 16;
        }
        at = value + size;
    }
    if (channels <= 0)
        h.fail("not a valid OpenEXR file: no channels");
    return {ImageFormat::OpenExr, checkedSide(h, width, "width"), checkedSide(h, height, "height"), channels};
}

// Radiance: text lines up to an empty one, then the resolution line, e.g. "-Y 512 +X 768".
ImageHeader hdrHeader(const HeaderBytes &h)
{
    const std::size_t headerEnd
        = std::string_view(h.text(0, std::min<std::size_t>(h.size(), std::size_t {64} * 1024))).find("\n\n");
    if (headerEnd == std::string_view::npos)
        h.fail("not a valid Radiance HDR: no end of header in its first 64 KiB");
    const std::size_t line = headerEnd + 2;
    const std::string_view rest = h.text(line, std::min<std::size_t>(h.size() - line, 64));
    char first[3] = {}, second[3] = {};
    long long a = 0, b = 0;
    if (std::sscanf(std::string(rest).c_str(), "%2s %lld %2s %lld", first, &a, second, &b) != 4)
        h.fail("not a valid Radiance HDR: no resolution line");
    // "-Y H +X W" is the usual order; "+X W -Y H" swaps the axes.
    const bool rowsFirst = first[1] == 'Y';
    return {ImageFormat::RadianceHdr, checkedSide(h, rowsFirst ? b : a, "width"),
        checkedSide(h, rowsFirst ? a : b, "height"), 3};
}

// Netpbm: "P1".."P6", then width and height as decimal text between blanks and # comments.
ImageHeader pnmHeader(const HeaderBytes &h)
{
    std::size_t at = 2;
    const auto number = [&]() -> std::int64_t {
        for (;;) {
            const char c = char(h.byte(at));
            if (c == '#')
                while (h.byte(at) != '\n')
                    ++at;
            else if (std::isspace(static_cast<unsigned char>(c)))
                ++at;
            else
                break;
        }
        std::int64_t value = 0;
        int digits = 0;
        for (; at < h.size() && std::isdigit(static_cast<unsigned char>(h.byte(at))) && digits < 12; ++at, ++digits)
            value = value * 10 + (h.byte(at) - '0');
        if (digits == 0)
            h.fail("not a valid PNM: no image size");
        return value;
    };
    const std::int64_t width = number();
    const std::int64_t height = number();
    const char kind = char(h.byte(1));
    const int channels = kind == '3' || kind == '6' ? 3 : 1;
    return {ImageFormat::Pnm, checkedSide(h, width, "width"), checkedSide(h, height, "height"), channels};
}

ImageHeader targaHeader(const HeaderBytes &h)
{
    // 18 bytes: id length, colour map type, image type, colour map spec, origin, size, depth.
    const std::uint32_t type = h.byte(2);
    if (type != 1 && type != 2 && type != 3 && type != 9 && type != 10 && type != 11)
        h.fail("not a valid Targa file: image type " + std::to_string(type));
    const std::uint32_t depth = h.byte(16);
    const int channels = type == 3 || type == 11 ? 1 : depth == 32 ? 4 : 3;
    return {ImageFormat::Targa, checkedSide(h, h.u16le(12), "width"), checkedSide(h, h.u16le(14), "height"), channels};
}

} // namespace

std::string lowerExtension(const std::string &path)
{
    std::string ext = std::filesystem::path(path).extension().string();
    if (!ext.empty())
        ext.erase(0, 1); // the dot
    std::transform(
        ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

const char *formatName(ImageFormat format)
{
    switch (format) {
    case ImageFormat::Png:
        return "PNG";
    case ImageFormat::Jpeg:
        return "JPEG";
    case ImageFormat::Bmp:
        return "BMP";
    case ImageFormat::Tiff:
        return "TIFF";
    case ImageFormat::OpenExr:
        return "OpenEXR";
    case ImageFormat::RadianceHdr:
        return "Radiance HDR";
    case ImageFormat::Pnm:
        return "PNM";
    case ImageFormat::Targa:
        return "Targa";
    case ImageFormat::Other:
        break;
    }
    return "other";
}

ImageHeader readImageHeader(const std::string &path, std::string_view bytes)
{
    const HeaderBytes h(path, bytes);
    const std::optional<ImageFormat> magic = formatOfMagic(bytes);
    const std::optional<ImageFormat> named = formatOfExtension(path);
    if (magic && named != magic)
        h.fail(std::string("is a ") + formatName(*magic) + " file, but its name says "
            + (named ? formatName(*named) : "another format"));
    // Targa is the one format without magic bytes: its name alone says what it is.
    if (named && !magic && *named != ImageFormat::Targa)
        h.fail(std::string("is not a ") + formatName(*named) + " file (its first bytes are not " + formatName(*named)
            + "'s signature)");
    switch (magic ? *magic : named.value_or(ImageFormat::Other)) {
    case ImageFormat::Png:
        return pngHeader(h);
    case ImageFormat::Jpeg:
        return jpegHeader(h);
    case ImageFormat::Bmp:
        return bmpHeader(h);
    case ImageFormat::Tiff:
        return tiffHeader(h);
    case ImageFormat::OpenExr:
        return exrHeader(h);
    case ImageFormat::RadianceHdr:
        return hdrHeader(h);
    case ImageFormat::Pnm:
        return pnmHeader(h);
    case ImageFormat::Targa:
        return targaHeader(h);
    case ImageFormat::Other:
        break;
    }
    return {};
}

} // namespace rt
