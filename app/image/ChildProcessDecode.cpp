// decodeImageInChildProcess: the decode of ImageDecoder.cpp in a forked child whose
// address space and CPU time are limited, its pixels sent back over a pipe.
#include "image/ImageDecoder.h"

#include "image/ImageFile.h"

#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <new>

// Built with AddressSanitizer (the sanitizer build, the fuzz targets): its runtime's hooks.
#if defined(__SANITIZE_ADDRESS__)
#define RT_ADDRESS_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define RT_ADDRESS_SANITIZER 1
#endif
#endif
#ifdef RT_ADDRESS_SANITIZER
#include <sanitizer/common_interface_defs.h>
#endif

namespace rt {

namespace {

[[noreturn]] void refuse(const std::string &path, const std::string &why)
{
    throw ImageError("cannot read image " + path + ": " + why);
}

// The child's answer on the pipe: a status word, then either the size and the pixels or
// the length and text of the error.
struct ChildAnswer {
    std::int32_t ok = 0;
    std::int32_t width = 0; // or the error's length
    std::int32_t height = 0;
};

bool writeAll(int fd, const void *data, std::size_t size)
{
    const char *p = static_cast<const char *>(data);
    while (size > 0) {
        const ssize_t n = ::write(fd, p, size);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return false;
        p += n;
        size -= static_cast<std::size_t>(n);
    }
    return true;
}

[[noreturn]] void runChild(int fd, const std::string &path, std::string_view bytes, const ImageHeader &header,
    const DecodeLimits &limits, std::chrono::milliseconds timeLimit)
{
    // The child is a plain decoder: a crash or a refused allocation ends it with the
    // default action and the parent says so. The handlers it inherited would report its
    // end as the parent's own (libFuzzer's would write a crash input for a decoder that
    // met its memory limit, as it should).
    for (const int signal : {SIGSEGV, SIGBUS, SIGABRT, SIGILL, SIGFPE, SIGXCPU})
        std::signal(signal, SIG_DFL);
#ifdef RT_ADDRESS_SANITIZER
    __sanitizer_set_death_callback(nullptr);
#endif
    // Memory: what the process maps already plus what this image can need (its floats
    // twice over, for the decoder's buffers and the conversion) and room for the decoder.
    long pages = 0;
    if (std::FILE *statm = std::fopen("/proc/self/statm", "r")) {
        if (std::fscanf(statm, "%ld", &pages) != 1)
            pages = 0;
        std::fclose(statm);
    }
    const rlim_t mapped = static_cast<rlim_t>(pages) * static_cast<rlim_t>(sysconf(_SC_PAGESIZE));
    const rlim_t imageBytes = static_cast<rlim_t>(limits.maxTexels) * maxImageChannels * sizeof(float);
    const rlim_t allowance = 2 * imageBytes + (rlim_t {256} << 20);
    const rlimit memory {mapped + allowance, mapped + allowance};
    setrlimit(RLIMIT_AS, &memory);
    const rlim_t seconds = static_cast<rlim_t>(timeLimit.count() + 999) / 1000;
    const rlimit cpu {seconds, seconds};
    setrlimit(RLIMIT_CPU, &cpu);
    ChildAnswer answer;
    try {
        const Image image = decodeImage(path, bytes, header, limits);
        answer = {1, image.width, image.height};
        const bool sent = writeAll(fd, &answer, sizeof answer)
            && writeAll(fd, image.pixels.data(), image.pixels.size() * sizeof(float));
        _exit(sent ? 0 : 1);
    } catch (const std::exception &e) {
        const bool outOfMemory = dynamic_cast<const std::bad_alloc *>(&e) != nullptr;
        const std::string message = outOfMemory ? "cannot read image " + path + ": its decoder asked for more than the "
                + std::to_string(allowance >> 20) + " MB it may use for an image of this budget"
                                                : std::string(e.what());
        answer = {0, static_cast<std::int32_t>(message.size()), 0};
        const bool sent = writeAll(fd, &answer, sizeof answer) && writeAll(fd, message.data(), message.size());
        _exit(sent ? 0 : 1);
    }
}

// Reads size bytes before the deadline; false on end of file, error or time out.
bool readAll(int fd, void *data, std::size_t size, std::chrono::steady_clock::time_point deadline)
{
    char *p = static_cast<char *>(data);
    while (size > 0) {
        const auto left
            = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
        if (left.count() <= 0)
            return false;
        pollfd ready {fd, POLLIN, 0};
        const int polled = ::poll(&ready, 1, static_cast<int>(std::min<long long>(left.count(), 1000)));
        if (polled < 0 && errno != EINTR)
            return false;
        if (polled <= 0)
            continue;
        const ssize_t n = ::read(fd, p, size);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return false;
        p += n;
        size -= static_cast<std::size_t>(n);
    }
    return true;
}

std::string describeEnd(int status, bool timedOut, std::chrono::milliseconds timeLimit)
{
    if (timedOut || (WIFSIGNALED(status) && (WTERMSIG(status) == SIGXCPU || WTERMSIG(status) == SIGKILL)))
        return "decoding took longer than the " + std::to_string(timeLimit.count()) + " ms left of the budget";
    if (WIFSIGNALED(status))
        return std::string("the decoder crashed (") + strsignal(WTERMSIG(status)) + ")";
    return "the decoder ran out of its memory or stopped without an answer";
}

} // namespace

Image decodeImageInChildProcess(const std::string &path, std::string_view bytes, const ImageHeader &header,
    const DecodeLimits &limits, std::chrono::milliseconds timeLimit)
{
    configureOpenImageIO();
    int fds[2];
    if (::pipe(fds) != 0)
        refuse(path, std::string("cannot start its decoder: ") + std::strerror(errno));
    std::fflush(nullptr);
    const pid_t child = ::fork();
    if (child < 0) {
        ::close(fds[0]);
        ::close(fds[1]);
        refuse(path, std::string("cannot start its decoder: ") + std::strerror(errno));
    }
    if (child == 0) {
        ::close(fds[0]);
        runChild(fds[1], path, bytes, header, limits, timeLimit);
    }
    ::close(fds[1]);
    const auto deadline = std::chrono::steady_clock::now() + timeLimit;
    ChildAnswer answer;
    Image image;
    std::string message;
    bool complete = readAll(fds[0], &answer, sizeof answer, deadline);
    if (complete && answer.ok == 1) {
        complete = answer.width > 0 && answer.height > 0 && answer.width <= limits.maxSide
            && answer.height <= limits.maxSide;
        if (complete) {
            image = Image(answer.width, answer.height);
            complete = readAll(fds[0], image.pixels.data(), image.pixels.size() * sizeof(float), deadline);
        }
    } else if (complete) {
        complete = answer.width >= 0 && answer.width <= 4096;
        if (complete) {
            message.resize(static_cast<std::size_t>(answer.width));
            complete = readAll(fds[0], message.data(), message.size(), deadline);
        }
    }
    const bool timedOut = !complete && std::chrono::steady_clock::now() >= deadline;
    if (!complete)
        ::kill(child, SIGKILL);
    ::close(fds[0]);
    int status = 0;
    while (::waitpid(child, &status, 0) < 0 && errno == EINTR) { }
    if (!complete)
        refuse(path, describeEnd(status, timedOut, timeLimit));
    if (answer.ok != 1)
        throw ImageError(message);
    return image;
}

} // namespace rt
