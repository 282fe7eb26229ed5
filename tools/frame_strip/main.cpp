// frame_strip OUT FRAME...: the frames side by side in OUT, 4 white pixels between
// them, through the project's own image reading and writing (rt::readImage,
// rt::writeImage). Made for the README's strip of the bouncing ball:
//   raytrace --render scenes/bouncing_ball.json --sequence ... -o frames/ball_%02d.png
//   frame_strip docs/images/bouncing_ball_strip.png frames/ball_*.png
#include "image/FrameStrip.h"
#include "image/ImageFile.h"
#include "scene/Scene.h"

#include <exception>
#include <iostream>

int main(int argc, char **argv)
{
    if (argc < 3) {
        std::cerr << "usage: frame_strip OUT FRAME..." << std::endl;
        return 2;
    }
    constexpr int gap = 4;
    try {
        std::vector<rt::Image> frames;
        for (int i = 2; i < argc; ++i)
            frames.push_back(rt::readImage(argv[i], rt::limits::maxImageSide));
        rt::writeImage(argv[1], rt::frameStrip(frames, gap, glm::vec3(1.0f)));
    } catch (const std::exception &e) {
        std::cerr << "frame_strip: " << e.what() << std::endl;
        return 1;
    }
    return 0;
}
