#include "ShaderVariants.h"

#include "scene/Effects.h"
#include "shader/EffectMask.h"

#include <algorithm>
#include <cstdint>

namespace rt::variants {

namespace {

// A choice of every switch as a bit mask: bit i is the table's i-th effect, the last bit
// "counts compiled in".
using Choice = std::uint32_t;

const std::vector<FeatureSwitch> &switches()
{
    static const std::vector<FeatureSwitch> table = featureSwitches();
    return table;
}

int switchCount()
{
    return static_cast<int>(switches().size()) + 1;
}

bool countsCompiledIn(Choice choice)
{
    return (choice >> switches().size()) & 1u;
}

// The feature set of a choice, with what a program of it has besides its flags: the ray
// queue's 16 entries where it refracts (featuresFor's first frame), and, compiled in,
// small object counts (none for a kind found through the hierarchy).
ShaderFeatures featuresOf(Choice choice)
{
    ShaderFeatures f;
    for (std::size_t i = 0; i < switches().size(); ++i)
        f.*switches()[i].flag = (choice >> i) & 1u;
    f.queueSize = f.refraction ? firstFrameQueueEntries : 1;
    if (countsCompiledIn(choice)) {
        f.sphereCount = f.sphereHierarchy ? -1 : (f.spheres ? 3 : 0);
        f.planeCount = f.planeHierarchy ? -1 : (f.planes ? 2 : 0);
        f.boxCount = f.boxHierarchy ? -1 : (f.boxes ? 2 : 0);
        f.lightCount = f.shadows ? 2 : 0;
    }
    return f;
}

Choice choiceOf(const ShaderFeatures &features, bool countsIn)
{
    Choice choice = countsIn ? Choice {1} << switches().size() : 0;
    for (std::size_t i = 0; i < switches().size(); ++i) {
        if (features.*switches()[i].flag)
            choice |= Choice {1} << i;
    }
    return choice;
}

bool on(Choice choice, int bit)
{
    return (choice >> bit) & 1u;
}

// Index of a pair in a table of every (first, second, values).
std::size_t pairIndex(int first, bool firstOn, int second, bool secondOn)
{
    return (static_cast<std::size_t>(first) * static_cast<std::size_t>(switchCount())
               + static_cast<std::size_t>(second))
        * 4
        + (firstOn ? 2 : 0) + (secondOn ? 1 : 0);
}

std::vector<SwitchPair> pairsOf(const std::vector<Choice> &choices)
{
    const int n = switchCount();
    std::vector<bool> seen(static_cast<std::size_t>(n) * n * 4, false);
    for (const Choice c : choices)
        for (int i = 0; i < n; ++i)
            for (int j = i + 1; j < n; ++j)
                seen[pairIndex(i, on(c, i), j, on(c, j))] = true;
    std::vector<SwitchPair> pairs;
    for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j)
            for (const bool a : {false, true})
                for (const bool b : {false, true})
                    if (seen[pairIndex(i, a, j, b)])
                        pairs.push_back({i, a, j, b});
    return pairs;
}

// Every choice whose flags the table allows (the counts switch is free).
const std::vector<Choice> &allowedChoices()
{
    static const std::vector<Choice> choices = [] {
        std::vector<Choice> result;
        const Choice flagsEnd = Choice {1} << switches().size();
        for (Choice flags = 0; flags < flagsEnd; ++flags) {
            if (!tableAllows(featuresOf(flags)))
                continue;
            result.push_back(flags);
            result.push_back(flags | flagsEnd);
        }
        return result;
    }();
    return choices;
}

// Greedy pairwise cover: each step takes the allowed choice that covers the most pairs
// not yet covered (the first such, in mask order, so the set is the same on every run).
std::vector<Choice> pairwiseChoices()
{
    const int n = switchCount();
    std::vector<bool> needed(static_cast<std::size_t>(n) * n * 4, false);
    std::size_t left = 0;
    for (const SwitchPair &p : allowedPairs()) {
        needed[pairIndex(p.first, p.firstOn, p.second, p.secondOn)] = true;
        ++left;
    }
    std::vector<Choice> chosen;
    while (left > 0) {
        Choice best = 0;
        std::size_t bestNew = 0;
        for (const Choice c : allowedChoices()) {
            std::size_t fresh = 0;
            for (int i = 0; i < n; ++i)
                for (int j = i + 1; j < n; ++j)
                    fresh += needed[pairIndex(i, on(c, i), j, on(c, j))] ? 1 : 0;
            if (fresh > bestNew) {
                bestNew = fresh;
                best = c;
            }
        }
        for (int i = 0; i < n; ++i)
            for (int j = i + 1; j < n; ++j) {
                const std::size_t index = pairIndex(i, on(best, i), j, on(best, j));
                if (needed[index]) {
                    needed[index] = false;
                    --left;
                }
            }
        chosen.push_back(best);
    }
    return chosen;
}

// The richest program: every effect the table allows together, but the Phong mode (which
// replaces the ray-traced shading), with the counts read from uniforms (the baseline's).
ShaderFeatures richest()
{
    ShaderFeatures f;
    for (const FeatureSwitch &s : switches())
        f.*s.flag = true;
    f.phongShading = false;
    f.queueSize = firstFrameQueueEntries;
    return f;
}

} // namespace

std::vector<std::string> switchNames()
{
    std::vector<std::string> names;
    for (const FeatureSwitch &s : switches())
        names.push_back(s.name);
    names.emplace_back("counts_compiled_in");
    return names;
}

std::vector<SwitchPair> allowedPairs()
{
    static const std::vector<SwitchPair> pairs = pairsOf(allowedChoices());
    return pairs;
}

std::vector<SwitchPair> coveredPairs(const std::vector<ShaderFeatures> &sets)
{
    std::vector<Choice> choices;
    for (const ShaderFeatures &f : sets)
        choices.push_back(choiceOf(f, f.lightCount >= 0));
    return pairsOf(choices);
}

std::vector<ShaderVariant> coveringVariants()
{
    std::vector<ShaderVariant> variants;
    const std::vector<Choice> pairwise = pairwiseChoices();
    for (std::size_t i = 0; i < pairwise.size(); ++i)
        variants.push_back({"pairwise_" + std::string(i < 10 ? "0" : "") + std::to_string(i), featuresOf(pairwise[i])});
    for (const FrameView view :
        {FrameView::Shaded, FrameView::Heatmap, FrameView::Normals, FrameView::Depth, FrameView::ObjectId})
        variants.push_back({"view_" + frameViewName(view), richest(), view});
    for (const std::string &effect : effectNames()) {
        Effects effects;
        switchEffectOff(effects, effect);
        variants.push_back({"effect_off_" + effect, withEffects(richest(), effects)});
    }
    return variants;
}

} // namespace rt::variants
