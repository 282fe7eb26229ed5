// Tests for app/platform: isolated work (IsolatedCall.h) through the platform's runner and
// through the in-process fallback, and the system facts (SystemFacts.h). The child
// process's own promises (a crash, a hang or a runaway allocation end only the child) are
// checked where the build has them (RT_PLATFORM=posix).
#include "platform/IsolatedCall.h"
#include "platform/SystemFacts.h"

#include <QtTest>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

using namespace rt::platform;
using namespace std::chrono_literals;

namespace {

// A megabyte of bytes that a wrong offset or a short read would change.
std::string patternAnswer()
{
    std::string answer(1 << 20, '\0');
    for (std::size_t i = 0; i < answer.size(); ++i)
        answer[i] = static_cast<char>((i * 2654435761u) >> 13);
    return answer;
}

const IsolationLimits roomy {std::size_t {256} << 20, 20s, std::size_t {4} << 20};

} // namespace

class PlatformTest : public QObject {
    Q_OBJECT

private slots:
    void bothRunnersReturnTheWorksAnswer()
    {
        const std::string expected = patternAnswer();
        for (const auto run : {runIsolated, runInThisProcess}) {
            const IsolatedOutcome outcome = run([] { return patternAnswer(); }, roomy);
            QCOMPARE(outcome.end, IsolatedOutcome::End::Answered);
            QCOMPARE(outcome.answer.size(), expected.size());
            QVERIFY(outcome.answer == expected);
        }
    }

    void emptyAnswerIsAnAnswer()
    {
        for (const auto run : {runIsolated, runInThisProcess}) {
            const IsolatedOutcome outcome = run([] { return std::string(); }, roomy);
            QCOMPARE(outcome.end, IsolatedOutcome::End::Answered);
            QVERIFY(outcome.answer.empty());
        }
    }

    void answerLongerThanTheLimitIsNoAnswer()
    {
        IsolationLimits limits = roomy;
        limits.maxAnswerBytes = 1000;
        for (const auto run : {runIsolated, runInThisProcess}) {
            const IsolatedOutcome outcome = run([] { return std::string(1001, 'x'); }, limits);
            QCOMPARE(outcome.end, IsolatedOutcome::End::NoAnswer);
            QVERIFY(outcome.answer.empty());
        }
    }

#if RT_PLATFORM_CHILD_PROCESS
    void workRunsInAProcessOfItsOwn()
    {
        QVERIFY(isolatesInChildProcess());
        static int touched = 0;
        const IsolatedOutcome outcome = runIsolated(
            [] {
                touched = 1;
                return std::to_string(touched);
            },
            roomy);
        QCOMPARE(outcome.answer, std::string("1"));
        QCOMPARE(touched, 0); // the child's memory, not this process's
    }

    void crashEndsOnlyTheChild()
    {
        const IsolatedOutcome outcome = runIsolated(
            []() -> std::string {
                std::raise(SIGSEGV);
                return "survived";
            },
            roomy);
        qInfo("crash: %s", outcome.detail.c_str());
        QCOMPARE(outcome.end, IsolatedOutcome::End::Crashed);
        QVERIFY(!outcome.detail.empty());
    }

    void workPastItsTimeIsStopped()
    {
        IsolationLimits limits = roomy;
        limits.time = 300ms;
        QElapsedTimer timer;
        timer.start();
        const IsolatedOutcome outcome = runIsolated(
            [] {
                volatile unsigned long long spins = 0;
                for (;;)
                    spins = spins + 1;
                return std::string();
            },
            limits);
        qInfo("stopped after %lld ms", timer.elapsed());
        QCOMPARE(outcome.end, IsolatedOutcome::End::TimedOut);
        QVERIFY(timer.elapsed() < 5000);
    }

    // 2 GB asked under a limit of 64 MB: refused in the child (std::bad_alloc, or, under
    // AddressSanitizer, the child's end), and this process goes on.
    void allocationPastTheMemoryLimitFailsInTheChild()
    {
        IsolationLimits limits = roomy;
        limits.memoryBytes = std::size_t {64} << 20;
        const IsolatedOutcome outcome = runIsolated(
            [] {
                try {
                    std::vector<char> huge(std::size_t {2} << 30, 'x');
                    return std::string(huge.back() == 'x' ? "allocated" : "?");
                } catch (const std::bad_alloc &) {
                    return std::string("refused");
                }
            },
            limits);
        qInfo("end %d, answer '%s'", static_cast<int>(outcome.end), outcome.answer.c_str());
        QVERIFY(outcome.answer != "allocated");
        QVERIFY(outcome.end != IsolatedOutcome::End::Answered || outcome.answer == "refused");
    }

    void factsComeFromTheSystem()
    {
        const std::string program = runningProgramPath();
        qInfo("program %s; CPU %s; load %s", program.c_str(), cpuModel().c_str(), loadAverage().c_str());
        QVERIFY(QString::fromStdString(program).endsWith(QStringLiteral("/test_platform")));
        QVERIFY(cpuModel() != "unknown CPU");
        bool number = false;
        QString::fromStdString(loadAverage()).toDouble(&number);
        QVERIFY(number);
    }

    void displayIsAnX11OrWaylandVariable()
    {
        const QByteArray display = qgetenv("DISPLAY");
        const QByteArray wayland = qgetenv("WAYLAND_DISPLAY");
        qunsetenv("DISPLAY");
        qunsetenv("WAYLAND_DISPLAY");
        const bool none = hasDisplay();
        qputenv("WAYLAND_DISPLAY", "wayland-0");
        const bool withWayland = hasDisplay();
        qunsetenv("WAYLAND_DISPLAY");
        qputenv("DISPLAY", ":7");
        const bool withX11 = hasDisplay();
        qputenv("DISPLAY", display);
        qputenv("WAYLAND_DISPLAY", wayland);
        QVERIFY(!none);
        QVERIFY(withWayland);
        QVERIFY(withX11);
    }
#else
    void workRunsInThisProcess()
    {
        QVERIFY(!isolatesInChildProcess());
    }
#endif
};

QTEST_MAIN(PlatformTest)
#include "test_platform.moc"
