// The benchmark's tables: the Pareto front of each scene, bench.csv and bench.md.
#pragma once

#include "bench/BenchRunner.h"

#include <optional>
#include <string>
#include <vector>

namespace rt {

// Flags the points no other point beats: one is on the front unless another is at
// least as fast and at least as accurate (RMSE), and strictly better in one of the two.
void markParetoFront(std::vector<PointResult> &points);

// The shader knob's two points, measured interleaved.
struct Speedup {
    double fullMs = 0.0;
    double specializedMs = 0.0;
    double ratio() const { return fullMs / specializedMs; }
};
std::optional<Speedup> specializationSpeedup(const SceneResult &result);

// One header line, then one row per point:
// scene,knob,value,ms_median,rmse,psnr,fraction_over_1_255,pareto (pareto 1 or 0, psnr "inf"
// for an exact match).
std::string benchCsv(const std::vector<SceneResult> &results);

// A table per scene with its settings, the converged reference, the specialised-vs-full
// speedup and the float-vs-double error. machine names the computer and GL renderer.
std::string benchMarkdown(const std::vector<SceneResult> &results, const std::string &machine);

// value printed with a printf pattern for one double ("%.1f"): the reports' numbers.
std::string formatted(const char *pattern, double value);

// A CSV field (RFC 4180): one with a comma, quote or line break is quoted, its quotes doubled.
std::string csvField(const std::string &text);

// Throws std::runtime_error naming the file when it cannot be written.
void writeTextFile(const std::string &path, const std::string &text);

} // namespace rt
