// raytrace --bench SCENE... [--out DIR] [--size WxH] [--rounds N] [--knobs LIST] [--backend egl|osmesa]
//
// Sweeps each scene's accuracy knobs (BenchPlan.h), times and measures every variant
// (BenchRunner.h), and writes DIR/bench.csv, DIR/bench.md and DIR/bench.png, with
// progress on stderr. Returns the exit status: 0 done, 2 a refused scene or bad
// arguments (an unknown knob), 1 any other failure; the one message goes to stderr.
#pragma once

#include "cli/CommandLine.h"

namespace rt {

int runBench(const CliOptions &options);

} // namespace rt
