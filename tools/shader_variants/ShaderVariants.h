// A covering set of the ray-tracing programs the renderer can compile: every effect of
// the shader feature table (ShaderFeatures.h) on and off beside every other, pairwise, as
// the table's dependencies allow (tableAllows), with the object counts compiled in (a
// specialised program) or read from uniforms (the baseline) as one more switch; each
// teaching view; each effect switched off (withEffects). A GLSL compiler that accepts
// every program of the set accepts every pair of choices the renderer makes.
#pragma once

#include "scene/FrameView.h"
#include "shader/ShaderFeatures.h"

#include <string>
#include <vector>

namespace rt::variants {

struct ShaderVariant {
    std::string label; // e.g. "pairwise_03", "view_normals", "effect_off_shadows"
    ShaderFeatures features;
    FrameView view = FrameView::Shaded;
};

// The switches the pairs are taken over: the table's effects, then "counts_compiled_in".
std::vector<std::string> switchNames();

// A pair of switches at a value each: (first, firstOn, second, secondOn), first < second.
struct SwitchPair {
    int first = 0;
    bool firstOn = false;
    int second = 0;
    bool secondOn = false;
};

// Every pair of switch values that some feature set the table allows has.
std::vector<SwitchPair> allowedPairs();

// The pairs the feature sets cover.
std::vector<SwitchPair> coveredPairs(const std::vector<ShaderFeatures> &sets);

// The covering set: the pairwise sets (chosen greedily, deterministic), then the views
// and the effects switched off, each on the richest program.
std::vector<ShaderVariant> coveringVariants();

} // namespace rt::variants
