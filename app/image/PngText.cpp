#include "image/PngText.h"

#include "image/ImageFile.h"

#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>

namespace rt {

namespace {

constexpr std::array<unsigned char, 8> pngSignature {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

std::uint32_t bigEndian32(const unsigned char *bytes)
{
    return (std::uint32_t {bytes[0]} << 24) | (std::uint32_t {bytes[1]} << 16) | (std::uint32_t {bytes[2]} << 8)
        | std::uint32_t {bytes[3]};
}

std::string readWholeFile(const std::string &path)
{
    std::ifstream file(path, std::ios::binary);
    if (!file)
        throw ImageError("cannot read " + path);
    file.seekg(0, std::ios::end);
    const std::streamoff size = file.tellg();
    if (size < 0 || size > maxPngTextFileBytes)
        throw ImageError(path + " is larger than " + std::to_string(maxPngTextFileBytes) + " bytes");
    file.seekg(0);
    std::string bytes(static_cast<std::size_t>(size), '\0');
    if (!file.read(bytes.data(), size))
        throw ImageError("cannot read " + path);
    return bytes;
}

} // namespace

bool isPngFile(const std::string &path)
{
    std::ifstream file(path, std::ios::binary);
    std::array<unsigned char, 8> start {};
    file.read(reinterpret_cast<char *>(start.data()), start.size());
    return file && start == pngSignature;
}

std::optional<std::string> readPngText(const std::string &path, const std::string &keyword)
{
    const std::string bytes = readWholeFile(path);
    const auto *data = reinterpret_cast<const unsigned char *>(bytes.data());
    if (bytes.size() < pngSignature.size() || std::memcmp(data, pngSignature.data(), pngSignature.size()) != 0)
        throw ImageError(path + " is not a PNG file");
    // Each chunk: 4 bytes length, 4 bytes type, the data, 4 bytes CRC.
    std::size_t at = pngSignature.size();
    while (at + 12 <= bytes.size()) {
        const std::uint32_t length = bigEndian32(data + at);
        if (length > bytes.size() - at - 12)
            throw ImageError(path + ": a PNG chunk runs past the end of the file");
        const std::string type(bytes, at + 4, 4);
        const std::size_t content = at + 8;
        if (type == "tEXt") {
            // keyword, a zero byte, the text (Latin-1; the project writes ASCII JSON).
            const std::string chunk(bytes, content, length);
            const std::size_t zero = chunk.find('\0');
            if (zero != std::string::npos && chunk.compare(0, zero, keyword) == 0 && zero == keyword.size())
                return chunk.substr(zero + 1);
        }
        if (type == "IEND")
            break;
        at = content + length + 4;
    }
    return std::nullopt;
}

} // namespace rt
