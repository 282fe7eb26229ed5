// Decoding image bytes into the project's Image, through OpenImageIO, in this process or
// isolated (on POSIX in a child process whose memory and time are bounded). ImageFile.cpp
// decides which.
#pragma once

#include "image/Image.h"
#include "image/ImageHeader.h"
#include "platform/IsolatedCall.h"

#include <chrono>
#include <string>
#include <string_view>

namespace rt {

// What one decode may produce: at most maxSide pixels a side and maxTexels in all.
struct DecodeLimits {
    int maxSide = 0;
    long long maxTexels = 0;
};

// Sets OpenImageIO up for the project, once per process; every read and write calls it
// first, so that it comes before OpenImageIO's first use and before any fork:
// - its own refusals of absurd headers, for the readers that check them (no image the
//   project reads needs more);
// - no OpenEXR thread pool: a forked child has none of its parent's threads, and a
//   decoder waiting there on the pool's workers would wait until it is killed;
// - its catalogue of readers built in the parent, not again in every child.
void configureOpenImageIO();

// The channels a file may have; only the first three (or one, grey) are decoded.
constexpr int maxImageChannels = 16;

// Decodes bytes (the content of path, format named by its extension) in this process.
// For a format with a header of the project's own (header.width > 0) the decoder must
// agree with it. Throws ImageError.
Image decodeImage(
    const std::string &path, std::string_view bytes, const ImageHeader &header, const DecodeLimits &limits);

// How isolated work runs: platform::runIsolated (the platform's way), or
// platform::runInThisProcess (the fallback, which the tests hold to the same answers).
using IsolatedRunner = platform::IsolatedOutcome (*)(const platform::IsolatedWork &, const platform::IsolationLimits &);

// The same decode as isolated work: on POSIX a forked child process limited to the memory
// the image can need and to timeLimit of CPU and wall time, where a decoder that crashes,
// runs out of memory or time only ends the child, and this throws ImageError saying which.
// Where the platform has no child processes, the decode runs here, unbounded.
Image decodeImageIsolated(const std::string &path, std::string_view bytes, const ImageHeader &header,
    const DecodeLimits &limits, std::chrono::milliseconds timeLimit, IsolatedRunner run = platform::runIsolated);

} // namespace rt
