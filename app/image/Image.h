// A linear-RGB float image, stored top row first: the one image type of the project.
//
// Renderers write it, OpenImageIO reads and writes it (ImageFile.h), tests
// compare it (ImageCompare.h). Three channels: the contract's images have no alpha.
#pragma once

#include <glm/vec3.hpp>

#include <cstddef>
#include <vector>

namespace rt {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<float> pixels; // width * height * 3 floats, row-major, top row first

    Image() = default;
    Image(int w, int h)
        : width(w)
        , height(h)
        , pixels(static_cast<std::size_t>(w) * h * 3, 0.0f)
    {
    }

    bool empty() const { return width <= 0 || height <= 0; }
    std::size_t index(int x, int y) const { return (static_cast<std::size_t>(y) * width + x) * 3; }
    glm::vec3 at(int x, int y) const
    {
        const std::size_t i = index(x, y);
        return {pixels[i], pixels[i + 1], pixels[i + 2]};
    }
    void set(int x, int y, const glm::vec3 &c)
    {
        const std::size_t i = index(x, y);
        pixels[i] = c.r;
        pixels[i + 1] = c.g;
        pixels[i + 2] = c.b;
    }
};

} // namespace rt
