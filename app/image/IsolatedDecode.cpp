// decodeImageIsolated: the decode of ImageDecoder.cpp as isolated work (platform/
// IsolatedCall.h): on POSIX in a child process whose memory and CPU time are limited, its
// pixels sent back as the work's answer.
#include "image/ImageDecoder.h"

#include "image/ImageFile.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <new>

namespace rt {

namespace {

[[noreturn]] void refuse(const std::string &path, const std::string &why)
{
    throw ImageError("cannot read image " + path + ": " + why);
}

// The answer's head: a status word, then either the size (followed by the pixels) or the
// length of the error's text (followed by the text).
struct DecodeAnswer {
    std::int32_t ok = 0;
    std::int32_t width = 0; // or the error's length
    std::int32_t height = 0;
};

constexpr std::size_t maxMessageBytes = 4096;

std::string answerWith(const DecodeAnswer &head, const void *payload, std::size_t payloadBytes)
{
    std::string answer(sizeof head + payloadBytes, '\0');
    std::memcpy(answer.data(), &head, sizeof head);
    if (payloadBytes > 0)
        std::memcpy(answer.data() + sizeof head, payload, payloadBytes);
    return answer;
}

// The work: decodes and answers with the pixels or the refusal's text. An allocation that
// the memory limit refuses is a refusal too, with the limit in its words.
std::string decodeAnswer(const std::string &path, std::string_view bytes, const ImageHeader &header,
    const DecodeLimits &limits, std::size_t allowance)
{
    try {
        const Image image = decodeImage(path, bytes, header, limits);
        return answerWith({1, image.width, image.height}, image.pixels.data(), image.pixels.size() * sizeof(float));
    } catch (const std::exception &e) {
        const bool outOfMemory = dynamic_cast<const std::bad_alloc *>(&e) != nullptr;
        std::string message = outOfMemory ? "cannot read image " + path + ": its decoder asked for more than the "
                + std::to_string(allowance >> 20) + " MB it may use for an image of this budget"
                                          : std::string(e.what());
        message.resize(std::min(message.size(), maxMessageBytes));
        return answerWith({0, static_cast<std::int32_t>(message.size()), 0}, message.data(), message.size());
    }
}

// The image or the refusal an answer holds; false for an answer that is neither (a
// size past the limits, a length that does not match).
bool readAnswer(const std::string &answer, const DecodeLimits &limits, Image &image, std::string &message)
{
    DecodeAnswer head;
    if (answer.size() < sizeof head)
        return false;
    std::memcpy(&head, answer.data(), sizeof head);
    const std::size_t payloadBytes = answer.size() - sizeof head;
    if (head.ok == 1) {
        if (head.width <= 0 || head.height <= 0 || head.width > limits.maxSide || head.height > limits.maxSide)
            return false;
        image = Image(head.width, head.height);
        if (payloadBytes != image.pixels.size() * sizeof(float))
            return false;
        std::memcpy(image.pixels.data(), answer.data() + sizeof head, payloadBytes);
        return true;
    }
    if (head.width < 0 || static_cast<std::size_t>(head.width) != payloadBytes)
        return false;
    message.assign(answer.data() + sizeof head, payloadBytes);
    return true;
}

} // namespace

Image decodeImageIsolated(const std::string &path, std::string_view bytes, const ImageHeader &header,
    const DecodeLimits &limits, std::chrono::milliseconds timeLimit, IsolatedRunner run)
{
    // Set up before the work starts, so that a child inherits OpenImageIO ready.
    configureOpenImageIO();
    // Memory beyond what the process maps already: what this image can need (its floats
    // twice over, for the decoder's buffers and the conversion) and room for the decoder.
    const std::size_t imageBytes = static_cast<std::size_t>(limits.maxTexels) * maxImageChannels * sizeof(float);
    const std::size_t allowance = 2 * imageBytes + (std::size_t {256} << 20);
    const std::size_t largestImageBytes = static_cast<std::size_t>(limits.maxTexels) * 3 * sizeof(float);
    const platform::IsolationLimits isolation {
        allowance, timeLimit, sizeof(DecodeAnswer) + std::max(largestImageBytes, maxMessageBytes)};
    const platform::IsolatedOutcome outcome
        = run([&] { return decodeAnswer(path, bytes, header, limits, allowance); }, isolation);
    using End = platform::IsolatedOutcome::End;
    Image image;
    std::string message;
    switch (outcome.end) {
    case End::Answered:
        if (!readAnswer(outcome.answer, limits, image, message))
            refuse(path, "the decoder ran out of its memory or stopped without an answer");
        if (!message.empty())
            throw ImageError(message);
        return image;
    case End::TimedOut:
        refuse(path, "decoding took longer than the " + std::to_string(timeLimit.count()) + " ms left of the budget");
    case End::Crashed:
        refuse(path, "the decoder crashed (" + outcome.detail + ")");
    case End::NotStarted:
        refuse(path, "cannot start its decoder: " + outcome.detail);
    case End::NoAnswer:
        break;
    }
    refuse(path, "the decoder ran out of its memory or stopped without an answer");
}

} // namespace rt
