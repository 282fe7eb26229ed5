// runIsolated on POSIX: the work in a forked child whose address space and CPU time are
// limited, its answer sent back over a pipe (IsolatedCall.h).
#include "platform/IsolatedCall.h"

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

namespace rt::platform {

namespace {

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

// The bytes this process maps now (Linux's /proc; 0 where there is none, and the limit
// is the allowance alone).
rlim_t mappedBytes()
{
    long pages = 0;
    if (std::FILE *statm = std::fopen("/proc/self/statm", "r")) {
        if (std::fscanf(statm, "%ld", &pages) != 1)
            pages = 0;
        std::fclose(statm);
    }
    return static_cast<rlim_t>(pages) * static_cast<rlim_t>(sysconf(_SC_PAGESIZE));
}

[[noreturn]] void runChild(int fd, const IsolatedWork &work, const IsolationLimits &limits)
{
    // The child is plain work: a crash or a refused allocation ends it with the default
    // action and the parent says so. The handlers it inherited would report its end as
    // the parent's own (libFuzzer's would write a crash input for a decoder that met its
    // memory limit, as it should).
    for (const int signal : {SIGSEGV, SIGBUS, SIGABRT, SIGILL, SIGFPE, SIGXCPU})
        std::signal(signal, SIG_DFL);
#ifdef RT_ADDRESS_SANITIZER
    __sanitizer_set_death_callback(nullptr);
#endif
    const rlim_t memory = mappedBytes() + static_cast<rlim_t>(limits.memoryBytes);
    const rlimit memoryLimit {memory, memory};
    setrlimit(RLIMIT_AS, &memoryLimit);
    const rlim_t seconds = static_cast<rlim_t>(limits.time.count() + 999) / 1000;
    const rlimit cpuLimit {seconds, seconds};
    setrlimit(RLIMIT_CPU, &cpuLimit);
    try {
        const std::string answer = work();
        const std::uint64_t size = answer.size();
        const bool sent = writeAll(fd, &size, sizeof size) && writeAll(fd, answer.data(), answer.size());
        _exit(sent ? 0 : 1);
    } catch (...) {
        _exit(1);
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

// How a child that sent no complete answer ended: CPU limit (SIGXCPU) and the parent's
// kill at the deadline are its time running out.
IsolatedOutcome describeEnd(int status, bool timedOut)
{
    IsolatedOutcome outcome;
    if (timedOut || (WIFSIGNALED(status) && (WTERMSIG(status) == SIGXCPU || WTERMSIG(status) == SIGKILL))) {
        outcome.end = IsolatedOutcome::End::TimedOut;
    } else if (WIFSIGNALED(status)) {
        outcome.end = IsolatedOutcome::End::Crashed;
        outcome.detail = strsignal(WTERMSIG(status));
    }
    return outcome;
}

IsolatedOutcome startFailed()
{
    IsolatedOutcome outcome;
    outcome.end = IsolatedOutcome::End::NotStarted;
    outcome.detail = std::strerror(errno);
    return outcome;
}

} // namespace

bool isolatesInChildProcess()
{
    return true;
}

IsolatedOutcome runIsolated(const IsolatedWork &work, const IsolationLimits &limits)
{
    int fds[2];
    if (::pipe(fds) != 0)
        return startFailed();
    std::fflush(nullptr);
    const pid_t child = ::fork();
    if (child < 0) {
        IsolatedOutcome outcome = startFailed();
        ::close(fds[0]);
        ::close(fds[1]);
        return outcome;
    }
    if (child == 0) {
        ::close(fds[0]);
        runChild(fds[1], work, limits);
    }
    ::close(fds[1]);
    const auto deadline = std::chrono::steady_clock::now() + limits.time;
    IsolatedOutcome outcome;
    std::uint64_t size = 0;
    bool complete = readAll(fds[0], &size, sizeof size, deadline) && size <= limits.maxAnswerBytes;
    if (complete) {
        outcome.answer.resize(static_cast<std::size_t>(size));
        complete = readAll(fds[0], outcome.answer.data(), outcome.answer.size(), deadline);
    }
    const bool timedOut = !complete && std::chrono::steady_clock::now() >= deadline;
    if (!complete)
        ::kill(child, SIGKILL);
    ::close(fds[0]);
    int status = 0;
    while (::waitpid(child, &status, 0) < 0 && errno == EINTR) { }
    if (!complete)
        return describeEnd(status, timedOut);
    outcome.end = IsolatedOutcome::End::Answered;
    return outcome;
}

} // namespace rt::platform
