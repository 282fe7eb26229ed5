#include "FrameReadback.h"

#include <algorithm>
#include <cstddef>

namespace rt::bounce {

Image readColorBuffer(const FixedFunctionGl &gl, int width, int height)
{
    std::vector<float> bottomUp(static_cast<std::size_t>(width) * height * 3);
    gl.glPixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.glReadPixels(0, 0, width, height, GL_RGB, GL_FLOAT, bottomUp.data());
    gl.checkError("glReadPixels");

    Image image(width, height);
    const std::size_t rowFloats = static_cast<std::size_t>(width) * 3;
    for (int y = 0; y < height; ++y) {
        const auto source = bottomUp.begin() + static_cast<std::ptrdiff_t>((height - 1 - y) * rowFloats);
        std::copy(source, source + static_cast<std::ptrdiff_t>(rowFloats),
            image.pixels.begin() + static_cast<std::ptrdiff_t>(y * rowFloats));
    }
    return image;
}

} // namespace rt::bounce
