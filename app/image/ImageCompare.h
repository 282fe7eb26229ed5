// Comparing two images of one size: the metrics tests and the benchmark report.
#pragma once

#include "image/Image.h"

#include <string>

namespace rt {

struct ImageDifference {
    double rmse = 0.0; // over all channels, values clamped to [0, 1]
    double psnr = 0.0; // dB, peak 1; +infinity for identical images
    double maxAbs = 0.0; // largest channel difference, unclamped
    double fractionOver = 0.0; // share of pixels with any channel off by more than the threshold
    int worstX = 0, worstY = 0; // where maxAbs is
    long long nonFinite = 0; // NaN or Inf channels in either image

    std::string summary() const; // one line for test logs
};

// Both images must be of one size (throws std::invalid_argument otherwise).
// A pixel counts toward fractionOver when some channel differs by more than threshold.
ImageDifference compareImages(const Image &actual, const Image &expected, double threshold);

// |actual - expected| per channel, scaled by gain, for a person to look at.
Image differenceImage(const Image &actual, const Image &expected, float gain);

// Number of NaN or infinite channels.
long long countNonFinite(const Image &image);

} // namespace rt
