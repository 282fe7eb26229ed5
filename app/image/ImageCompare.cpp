#include "image/ImageCompare.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace rt {

namespace {

double clamp01(double v)
{
    return v > 0.0 ? (v < 1.0 ? v : 1.0) : 0.0;
}

void requireSameSize(const Image &a, const Image &b)
{
    if (a.width != b.width || a.height != b.height)
        throw std::invalid_argument("images differ in size: " + std::to_string(a.width) + "x" + std::to_string(a.height)
            + " vs " + std::to_string(b.width) + "x" + std::to_string(b.height));
}

} // namespace

std::string ImageDifference::summary() const
{
    char line[256];
    std::snprintf(line, sizeof line,
        "PSNR %.2f dB, RMSE %.3g, max |diff| %.3g at (%d,%d), %.3f%% pixels over threshold, %lld non-finite", psnr,
        rmse, maxAbs, worstX, worstY, fractionOver * 100.0, nonFinite);
    return line;
}

long long countNonFinite(const Image &image)
{
    long long n = 0;
    for (float v : image.pixels)
        n += std::isfinite(v) ? 0 : 1;
    return n;
}

ImageDifference compareImages(const Image &actual, const Image &expected, double threshold)
{
    requireSameSize(actual, expected);
    ImageDifference d;
    d.nonFinite = countNonFinite(actual) + countNonFinite(expected);
    double sumSquares = 0.0;
    long long pixelsOver = 0;
    for (int y = 0; y < actual.height; ++y) {
        for (int x = 0; x < actual.width; ++x) {
            bool over = false;
            for (int c = 0; c < 3; ++c) {
                const std::size_t i = actual.index(x, y) + c;
                const double a = actual.pixels[i], e = expected.pixels[i];
                const double diff = std::abs(a - e);
                const double clamped = clamp01(a) - clamp01(e);
                sumSquares += clamped * clamped;
                if (!(diff <= threshold)) // NaN counts as over
                    over = true;
                if (diff > d.maxAbs || std::isnan(diff)) {
                    d.maxAbs = std::isnan(diff) ? std::numeric_limits<double>::infinity() : diff;
                    d.worstX = x;
                    d.worstY = y;
                }
            }
            pixelsOver += over ? 1 : 0;
        }
    }
    const double channels = 3.0 * actual.width * actual.height;
    const double pixels = static_cast<double>(actual.width) * actual.height;
    d.rmse = channels > 0 ? std::sqrt(sumSquares / channels) : 0.0;
    d.psnr = d.rmse > 0 ? -20.0 * std::log10(d.rmse) : std::numeric_limits<double>::infinity();
    d.fractionOver = pixels > 0 ? pixelsOver / pixels : 0.0;
    return d;
}

Image differenceImage(const Image &actual, const Image &expected, float gain)
{
    requireSameSize(actual, expected);
    Image out(actual.width, actual.height);
    for (std::size_t i = 0; i < out.pixels.size(); ++i)
        out.pixels[i] = std::abs(actual.pixels[i] - expected.pixels[i]) * gain;
    return out;
}

} // namespace rt
