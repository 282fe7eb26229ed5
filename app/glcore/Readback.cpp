#include "glcore/Readback.h"

#include <cstddef>
#include <vector>

namespace rt {

Image readColorBuffer(const GlFunctions &gl, int width, int height)
{
    // RGBA floats: 16-byte pixels, so no row needs a pack alignment other than GL's 4.
    std::vector<float> bottomUp(static_cast<std::size_t>(width) * height * 4);
    gl.glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, bottomUp.data());
    gl.check("reading the frame back");
    Image image(width, height);
    for (int y = 0; y < height; ++y) {
        const float *pixel = &bottomUp[static_cast<std::size_t>(height - 1 - y) * width * 4];
        for (int x = 0; x < width; ++x, pixel += 4)
            image.set(x, y, {pixel[0], pixel[1], pixel[2]});
    }
    return image;
}

std::vector<unsigned char> readSecondByteBuffer(const GlFunctions &gl, int width, int height)
{
    std::vector<unsigned char> bytes(static_cast<std::size_t>(width) * height);
    gl.glReadBuffer(GL_COLOR_ATTACHMENT1);
    // One-byte pixels: rows are packed tightly, not padded to GL's default 4 bytes.
    gl.glPixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.glReadPixels(0, 0, width, height, GL_RED_INTEGER, GL_UNSIGNED_BYTE, bytes.data());
    gl.glPixelStorei(GL_PACK_ALIGNMENT, 4);
    gl.glReadBuffer(GL_COLOR_ATTACHMENT0);
    gl.check("reading the pixels' flags back");
    return bytes;
}

} // namespace rt
