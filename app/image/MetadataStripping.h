// Keeps a decoder from reading what the project never uses. A texture or skybox face is
// pixels only: text, EXIF, ICC profiles, thumbnails and comments are dropped from the
// bytes before OpenImageIO sees them, so a damaged or hostile metadata chunk cannot make
// the decoder allocate or spend time (docs/image-loading.md).
#pragma once

#include "image/ImageHeader.h"

#include <string>
#include <string_view>

namespace rt {

// The bytes the decoder is given for the file at path:
// - PNG: the signature and the chunks that carry pixels (IHDR, PLTE, tRNS, IDAT, IEND),
//   after checking that every chunk lies inside the file;
// - JPEG: every segment but APP1..APP13, APP15 and COM (APP0 JFIF and APP14 Adobe say
//   how to read the colours and are kept), after checking the segments up to the image data;
// - other formats: bytes unchanged.
// Throws ImageError (naming path) on a chunk or segment that runs past the end of the file.
std::string stripMetadata(const std::string &path, ImageFormat format, std::string_view bytes);

} // namespace rt
