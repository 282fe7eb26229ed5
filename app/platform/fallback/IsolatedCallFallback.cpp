// runIsolated where there is no child process to run work in: the work runs in this
// process (IsolatedCall.h says what that gives up).
#include "platform/IsolatedCall.h"

namespace rt::platform {

bool isolatesInChildProcess()
{
    return false;
}

IsolatedOutcome runIsolated(const IsolatedWork &work, const IsolationLimits &limits)
{
    return runInThisProcess(work, limits);
}

} // namespace rt::platform
