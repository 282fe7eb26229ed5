// raytrace --bench SCENE... [--out DIR] [--size WxH] [--rounds N] [--knobs LIST] [--backend egl|osmesa|qt]
// raytrace --bench --scaling [--counts LIST] [--no-povray] [--out DIR] [--size WxH] [--rounds N] [--backend ...]
// raytrace --bench --mesh [--triangles N] [--no-povray] [--out DIR] [--size WxH] [--rounds N] [--backend ...]
//
// With --scaling: the sweep of ScalingSweep.h, written to DIR/scaling.csv, .md and .png.
// With --mesh: the glass mesh of MeshBench.h, written to DIR/mesh.csv and .md.
// Sweeps each scene's accuracy knobs (BenchPlan.h), times and measures every variant
// (BenchRunner.h), and writes DIR/bench.csv, DIR/bench.md and DIR/bench.png, with
// progress on stderr. Returns the exit status: 0 done, 2 a refused scene or bad
// arguments (an unknown knob), 1 any other failure; the one message goes to stderr.
#pragma once

#include "cli/CommandLine.h"

namespace rt {

int runBench(const CliOptions &options);

// raytrace --ball-field N -o OUT.json: writes the generated ball-field sample scene
// (ScalingScene.h), its texture path written relative to OUT's folder and its skybox the
// bundled one. Returns the exit status (0, or 1 when OUT cannot be written).
int writeBallField(const CliOptions &options);

} // namespace rt
