// Reading and writing image files: every image file of the project goes through here
// (OpenImageIO), so formats are decided in one place.
#pragma once

#include "image/Image.h"

#include <stdexcept>
#include <string>

namespace rt {

// An image file that could not be read or written; what() names the file and why.
class ImageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Reads any format OpenImageIO knows into linear float RGB, top row first, values as
// stored (8-bit files map 0..255 to 0..1, no sRGB decoding). A grey image is
// replicated to RGB; an alpha channel is dropped. Refuses images wider or taller than
// maxSide. Throws ImageError.
Image readImage(const std::string &path, int maxSide);

// Writes by the extension: .png 8-bit clamped to [0, 1], no gamma; .exr 32-bit float,
// unclamped; any other extension OpenImageIO writes, as it converts. Throws ImageError.
void writeImage(const std::string &path, const Image &image);

// Whether writeImage knows a format for path's extension (checked before long renders).
bool canWriteImageFormat(const std::string &path);

} // namespace rt
