// Reading and writing image files: every image file of the project goes through here
// (OpenImageIO), so formats are decided in one place.
#pragma once

#include "image/Image.h"
#include "image/ImageBudget.h"

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace rt {

// An image file that could not be read or written; what() names the file and why.
class ImageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Reads any format OpenImageIO knows into linear float RGB, top row first, values as
// stored (8-bit files map 0..255 to 0..1, no sRGB decoding). A grey image is
// replicated to RGB; an alpha channel is dropped. Before decoding: the format is found
// from the file's magic bytes (a mismatch with the extension is refused), the header is
// read and its size charged to budget, metadata is stripped; TIFF, OpenEXR and formats
// without a header parser of the project's own decode in a bounded child process
// (docs/image-loading.md). Throws ImageError naming the file.
Image readImage(const std::string &path, ImageBudget &budget);
// The same with a budget of its own: one image of at most maxSide pixels a side.
Image readImage(const std::string &path, int maxSide);

// Writes by the extension: .png 8-bit clamped to [0, 1], no gamma; .exr 32-bit float,
// unclamped; any other extension OpenImageIO writes, as it converts. Throws ImageError.
void writeImage(const std::string &path, const Image &image);
// The same, with text stored in the file beside the pixels (keyword, text; a PNG keeps
// each in a tEXt chunk, read back with PngText.h): a screenshot's camera and settings.
using ImageText = std::vector<std::pair<std::string, std::string>>;
void writeImage(const std::string &path, const Image &image, const ImageText &text);

// Whether writeImage knows a format for path's extension (checked before long renders).
bool canWriteImageFormat(const std::string &path);

} // namespace rt
