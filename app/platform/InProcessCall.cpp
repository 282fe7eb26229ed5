// runInThisProcess: the isolation fallback, the same on every platform (IsolatedCall.h).
#include "platform/IsolatedCall.h"

namespace rt::platform {

IsolatedOutcome runInThisProcess(const IsolatedWork &work, const IsolationLimits &limits)
{
    IsolatedOutcome outcome;
    outcome.answer = work();
    if (outcome.answer.size() > limits.maxAnswerBytes) {
        outcome.answer.clear();
        return outcome;
    }
    outcome.end = IsolatedOutcome::End::Answered;
    return outcome;
}

} // namespace rt::platform
