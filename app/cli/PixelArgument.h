// The X,Y of --explain and --ray-tree: a pixel of the image, x from the left, y from the
// top row (the reference's pixel (i, j)).
#pragma once

#include <QString>

#include <string>

namespace rt {

struct PickedPixel {
    int x = 0;
    int y = 0;
};

// Reads "X,Y" (two whole numbers >= 0) and checks that the pixel lies inside a width x
// height image; throws UsageError naming `option` otherwise.
PickedPixel parsePixelArgument(const QString &text, const std::string &option, int width, int height);

} // namespace rt
