// The text a PNG carries in its tEXt chunks: how a screenshot keeps its camera and
// settings (writeImage's text, the window's P key) for `raytrace --camera` to read back.
//
// Read here, chunk by chunk with every length checked against the file, not through the
// decoder: images read for a scene have their metadata stripped before decoding
// (MetadataStripping.h), and this reads nothing but text.
#pragma once

#include <optional>
#include <string>

namespace rt {

// A PNG file of at most this many bytes is searched for text.
constexpr long long maxPngTextFileBytes = 256LL * 1024 * 1024;

// Whether the file starts with the PNG signature.
bool isPngFile(const std::string &path);

// The text of the first tEXt chunk with this keyword, or nothing. Throws ImageError
// (naming path) for a file that cannot be read, is not a PNG, or has a chunk running past
// its end.
std::optional<std::string> readPngText(const std::string &path, const std::string &keyword);

} // namespace rt
