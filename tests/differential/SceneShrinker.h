// Shrinking a scene on which the tracers disagree to a small one on which they still do:
// greedy passes that drop objects, lights, materials and optional keys, round numbers
// and halve the image, keeping each step only while the disagreement stays. What is
// left is what the disagreement needs: the regression scene a person can read.
#pragma once

#include <QJsonObject>

#include <functional>

namespace rt::differential {

struct ShrinkCase {
    QJsonObject scene;
    int width = 0;
    int height = 0;
};

// True when the candidate is a valid scene on which the disagreement is still there.
using StillDisagrees = std::function<bool(const ShrinkCase &)>;

// Passes until none makes the case smaller; `start` must disagree.
ShrinkCase shrinkScene(const ShrinkCase &start, const StillDisagrees &stillDisagrees);

} // namespace rt::differential
