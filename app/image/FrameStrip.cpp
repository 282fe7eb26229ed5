#include "image/FrameStrip.h"

namespace rt {

Image frameStrip(const std::vector<Image> &frames, int gap, const glm::vec3 &gapColor)
{
    if (frames.empty())
        throw std::invalid_argument("a strip needs at least one frame");
    if (gap < 0)
        throw std::invalid_argument("the gap between frames must be >= 0");
    int width = gap * (static_cast<int>(frames.size()) - 1);
    const int height = frames.front().height;
    for (const Image &frame : frames) {
        if (frame.empty())
            throw std::invalid_argument("a frame of a strip is empty");
        if (frame.height != height)
            throw std::invalid_argument("the frames of a strip must have one height");
        width += frame.width;
    }
    Image strip(width, height);
    int left = 0;
    for (std::size_t f = 0; f < frames.size(); ++f) {
        const Image &frame = frames[f];
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < frame.width; ++x)
                strip.set(left + x, y, frame.at(x, y));
        left += frame.width;
        if (f + 1 < frames.size()) {
            for (int y = 0; y < height; ++y)
                for (int x = 0; x < gap; ++x)
                    strip.set(left + x, y, gapColor);
            left += gap;
        }
    }
    return strip;
}

} // namespace rt
