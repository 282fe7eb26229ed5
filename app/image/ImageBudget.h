// What a set of images loaded together may cost: a scene's textures and skybox faces
// share one budget of decoded texels, file bytes and loading time, so that no file, and
// no sum of files each under its own limit, can take the machine's memory or stall a
// reload for long. Every charge is made before the cost is paid: a file's size before
// it is read, its texels (from its header) before it is decoded (docs/image-loading.md).
#pragma once

#include <chrono>
#include <string>

namespace rt {

struct ImageBudgetLimits {
    int maxSide = 4096; // pixels a side, per image
    long long maxTexels = 0; // decoded texels, all images together
    long long maxFileBytes = 0; // bytes read from files, all images together
    std::chrono::milliseconds maxTime {0}; // wall time from the budget's creation
};

class ImageBudget {
public:
    explicit ImageBudget(const ImageBudgetLimits &limits);
    // The budget of one image file on its own, with the per-file defaults below.
    static ImageBudget forOneImage(int maxSide);

    // The defaults of a single image: a 4096² RGBA float EXR is 256 MiB uncompressed.
    static constexpr long long defaultMaxFileBytes = 256LL * 1024 * 1024;
    static constexpr std::chrono::milliseconds defaultMaxTime {10000};

    int maxSide() const { return m_limits.maxSide; }
    long long texelsLeft() const { return m_limits.maxTexels - m_texels; }
    // Each throws ImageError naming path when the charge would exceed the budget.
    void chargeFileBytes(const std::string &path, long long bytes);
    void chargeTexels(const std::string &path, int width, int height);
    // What is left of the time; throws ImageError naming path when none is.
    std::chrono::milliseconds timeLeft(const std::string &path) const;

private:
    ImageBudgetLimits m_limits;
    std::chrono::steady_clock::time_point m_start;
    long long m_texels = 0;
    long long m_fileBytes = 0;
};

} // namespace rt
