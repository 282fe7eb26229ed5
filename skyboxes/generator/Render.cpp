#include "generator/Render.h"

#include "generator/CubeFace.h"

#include <algorithm>
#include <atomic>
#include <functional>
#include <thread>
#include <vector>

namespace rt::skygen {

namespace {

// Sample offsets inside a texel, (i + 0.5) / samplesPerAxis for i = 0..n-1.
double sampleOffset(int i)
{
    return (i + 0.5) / samplesPerAxis;
}

// Runs renderRow(y) for every row, rows shared among the cores. Each texel depends on
// its coordinates alone, so the image is the same however the rows are split.
void forEachRow(int height, const std::function<void(int)> &renderRow)
{
    std::atomic<int> nextRow {0};
    auto worker = [&] {
        for (int y = nextRow++; y < height; y = nextRow++)
            renderRow(y);
    };
    const unsigned cores = std::max(1U, std::thread::hardware_concurrency());
    std::vector<std::thread> helpers;
    for (unsigned i = 1; i < cores; ++i)
        helpers.emplace_back(worker);
    worker();
    for (std::thread &helper : helpers)
        helper.join();
}

} // namespace

Image renderCubeFace(SkyModel model, int face, int size)
{
    Image image(size, size);
    forEachRow(size, [&](int y) {
        for (int x = 0; x < size; ++x) {
            glm::dvec3 sum(0.0);
            for (int j = 0; j < samplesPerAxis; ++j) {
                for (int i = 0; i < samplesPerAxis; ++i)
                    sum += model(cubeFaceDirection(face, (x + sampleOffset(i)) / size, (y + sampleOffset(j)) / size));
            }
            image.set(x, y, glm::vec3(sum / double(samplesPerAxis * samplesPerAxis)));
        }
    });
    return image;
}

Image renderTexture(TextureModel model, int width, int height)
{
    Image image(width, height);
    forEachRow(height, [&](int y) {
        for (int x = 0; x < width; ++x) {
            glm::dvec3 sum(0.0);
            for (int j = 0; j < samplesPerAxis; ++j) {
                for (int i = 0; i < samplesPerAxis; ++i)
                    sum += model((x + sampleOffset(i)) / width, 1.0 - (y + sampleOffset(j)) / height);
            }
            image.set(x, y, glm::vec3(sum / double(samplesPerAxis * samplesPerAxis)));
        }
    });
    return image;
}

} // namespace rt::skygen
