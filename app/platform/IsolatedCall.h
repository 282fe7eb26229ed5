// Running a piece of work where a crash, a runaway allocation or a hang of third-party code
// (an image decoder fed a hostile file) ends only that work, not the program: the one
// place where the project asks the operating system for a process of its own.
//
// Two implementations, chosen by CMake (app/platform/CMakeLists.txt):
// - posix/:    the work runs in a forked child whose address space and CPU time are
//              limited (setrlimit), its answer sent back over a pipe; a crash, a refused
//              allocation or the time running out end the child, and the outcome says which.
// - fallback/: the work runs in this process (runInThisProcess): the same answers for work
//              that finishes, but no memory or time bound, and a crash is the program's.
// runInThisProcess is built on every platform, so the fallback is tested everywhere.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <string>

namespace rt::platform {

// What one piece of isolated work may use.
struct IsolationLimits {
    // Memory the work may map beyond what the process maps when it starts.
    std::size_t memoryBytes = 0;
    // CPU time and wall time alike.
    std::chrono::milliseconds time {0};
    // The longest answer accepted; a longer one counts as no answer.
    std::size_t maxAnswerBytes = 0;
};

// How the work ended and, when it answered, its answer.
struct IsolatedOutcome {
    enum class End {
        Answered, // the work returned; answer holds its bytes
        TimedOut, // it ran past IsolationLimits::time (or was killed)
        Crashed, // it ended on a signal; detail names it
        NoAnswer, // it ended without a (complete, short enough) answer: e.g. out of memory
        NotStarted, // no process could be made for it; detail says why
    };
    End end = End::NoAnswer;
    std::string answer;
    std::string detail;
};

// The work: its answer as bytes. It reports its own failures in that answer (catching what
// it throws); an exception escaping it is no answer in a child process, and escapes
// runInThisProcess.
using IsolatedWork = std::function<std::string()>;

// The platform's isolation: runInChildProcess where there is one (POSIX), runInThisProcess
// where there is not.
IsolatedOutcome runIsolated(const IsolatedWork &work, const IsolationLimits &limits);

// True where runIsolated runs the work in a process of its own (and its limits hold).
bool isolatesInChildProcess();

// The fallback on every platform: calls the work here and returns its answer; the limits
// are not enforced (an answer over maxAnswerBytes still counts as none, as in a child).
IsolatedOutcome runInThisProcess(const IsolatedWork &work, const IsolationLimits &limits);

} // namespace rt::platform
