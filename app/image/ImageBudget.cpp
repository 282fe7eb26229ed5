#include "image/ImageBudget.h"

#include "image/ImageFile.h"

namespace rt {

ImageBudget::ImageBudget(const ImageBudgetLimits &limits)
    : m_limits(limits)
    , m_start(std::chrono::steady_clock::now())
{
}

ImageBudget ImageBudget::forOneImage(int maxSide)
{
    return ImageBudget({maxSide, static_cast<long long>(maxSide) * maxSide, defaultMaxFileBytes, defaultMaxTime});
}

void ImageBudget::chargeFileBytes(const std::string &path, long long bytes)
{
    if (bytes > m_limits.maxFileBytes - m_fileBytes)
        throw ImageError("image " + path + " is " + std::to_string(bytes) + " bytes; with the "
            + std::to_string(m_fileBytes) + " bytes read before it, that is over the budget of "
            + std::to_string(m_limits.maxFileBytes) + " bytes of image files");
    m_fileBytes += bytes;
}

void ImageBudget::chargeTexels(const std::string &path, int width, int height)
{
    if (width > m_limits.maxSide || height > m_limits.maxSide)
        throw ImageError("image " + path + " is " + std::to_string(width) + "x" + std::to_string(height)
            + ", larger than the limit of " + std::to_string(m_limits.maxSide) + " pixels a side");
    const long long texels = static_cast<long long>(width) * height;
    if (texels > m_limits.maxTexels - m_texels)
        throw ImageError("image " + path + " is " + std::to_string(width) + "x" + std::to_string(height) + "; with the "
            + std::to_string(m_texels) + " texels decoded before it, that is over the budget of "
            + std::to_string(m_limits.maxTexels) + " texels");
    m_texels += texels;
}

std::chrono::milliseconds ImageBudget::timeLeft(const std::string &path) const
{
    using namespace std::chrono;
#ifdef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
    // The fuzz targets (tests/fuzz): the budget does not age. What is left of the wall time
    // says how busy the machine is, not what the input is: on a loaded machine a cube map's
    // six child-process decodes ran out of it, and that refusal's path, new coverage to
    // libFuzzer, made two runs of one seed differ. Each decode keeps the whole limit, and
    // libFuzzer's -timeout stops an input that hangs.
    (void)path;
    return m_limits.maxTime;
#else
    const auto left = m_limits.maxTime - duration_cast<milliseconds>(steady_clock::now() - m_start);
    if (left <= milliseconds(0))
        throw ImageError("image " + path + ": loading the images took longer than the budget of "
            + std::to_string(m_limits.maxTime.count()) + " ms");
    return left;
#endif
}

} // namespace rt
