// raytrace --bench --mesh --load [--triangles N]: how long a large mesh takes from its file
// to the first frame, step by step, and what it holds in memory.
//
// The knot, its OBJ file and its scene file are made as for the mesh benchmark
// (MeshBench.h). Then, in this process: the scene file is loaded (the OBJ read and checked,
// the transform applied), a GL context made, the scene set (the program, the bounding
// hierarchy's build, the packing and the upload: RayRenderer::lastSetupTimes), the first
// frame traced and read back, and two warm frames. Then the scene file is written again with
// its light's colour changed and reloaded into the same renderer, as the window reloads an
// edited file: its meshes' files unchanged, the loader hands over the same triangles and the
// renderer keeps their hierarchy and buffers.
#pragma once

#include "bench/MeshBench.h"

#include <string>

namespace rt {

struct MeshLoadResult {
    std::string glRenderer;
    MeshBenchOptions options;
    TorusKnotShape knot;
    int triangles = 0;
    double loadMs = 0.0; // loadSceneFile
    double contextMs = 0.0; // the GL context and the renderer
    RayRenderer::SetupTimes setup; // the first setScene
    double setupMs = 0.0; // all of it
    double firstFrameMs = 0.0; // draw and readback
    double warmFrameMs = 0.0; // the better of two
    double reloadLoadMs = 0.0; // loadSceneFile of the edited file
    RayRenderer::SetupTimes reloadSetup;
    double reloadSetupMs = 0.0;
    int hierarchyBuilds = 0; // after the reload: 1 where the reload kept the tree
    std::size_t sceneTriangleBytes = 0; // Scene::triangles (TriangleList::byteSize)
    long long peakResidentKb = 0; // the process's, at the end (getrusage)
    // The process's CPU time (all its threads) from the start of the load to the end of the
    // first frame: on a machine shared with other work, what the wall times would be alone
    // on idle cores, at most.
    double loadCpuMs = 0.0, setupCpuMs = 0.0, firstFrameCpuMs = 0.0;
};

// Throws what runMeshBench throws.
MeshLoadResult runMeshLoadBench(const QJsonObject &showcase, const std::string &sceneDir,
    const MeshBenchOptions &options, const MeshBenchProgress &progress);

// The steps as a table, with the settings and the machine.
std::string meshLoadMarkdown(const MeshLoadResult &result, const std::string &machine);
// step,ms rows.
std::string meshLoadCsv(const MeshLoadResult &result);

} // namespace rt
