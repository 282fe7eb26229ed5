// Running POV-Ray 3.7 on an exported scene (PovRayExport.h) and reading its trace time.
//
// POV-Ray prints its statistics on stderr; the line
//   "  Trace Time:       0 hours  0 minutes  1 seconds (1.234 seconds)"
// gives the time spent tracing, without parsing the file and building its bounding
// hierarchy (those are "Parse Time" and "Bounding Time"): the counterpart of the
// tracer's warm frame, whose program and buffers are ready before it is timed.
#pragma once

#include <optional>
#include <string>

namespace rt {

// The seconds in the "Trace Time:" line of POV-Ray's statistics, in ms; empty when the
// text has no such line.
std::optional<double> parseTraceTimeMs(const std::string &statistics);

// The povray program on PATH ($RAYTRACE_POVRAY, a name or a path, where that is set);
// empty when there is no such executable.
std::string findPovRay();

struct PovRayResult {
    bool ok = false;
    double traceMs = 0.0;
    std::string error; // when !ok: why, with the end of POV-Ray's output
};

// povray +W<width> +H<height> -D +WT<threads> +I<pov> +O<image> File_Gamma=1.0, run in
// the .pov's folder (POV-Ray's default file-security settings let it read only there,
// which is why the export writes its images beside the .pov). image is a PNG path.
PovRayResult runPovRay(const std::string &program, const std::string &povFile, const std::string &image, int width,
    int height, int threads);

} // namespace rt
