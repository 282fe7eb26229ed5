#include "bench/BenchReport.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace rt {

namespace {

std::string psnrText(double psnr, const char *pattern)
{
    return std::isfinite(psnr) ? formatted(pattern, psnr) : "inf";
}

} // namespace

std::string formatted(const char *pattern, double value)
{
    char text[64];
    std::snprintf(text, sizeof text, pattern, value);
    return text;
}

std::string csvField(const std::string &text)
{
    if (text.find_first_of(",\"\n\r") == std::string::npos)
        return text;
    std::string quoted = "\"";
    for (const char c : text) {
        quoted += c;
        if (c == '"')
            quoted += '"';
    }
    return quoted + "\"";
}

void markParetoFront(std::vector<PointResult> &points)
{
    for (PointResult &candidate : points) {
        candidate.pareto = std::none_of(points.begin(), points.end(), [&](const PointResult &other) {
            const bool noWorse = other.msMedian <= candidate.msMedian && other.error.rmse <= candidate.error.rmse;
            const bool better = other.msMedian < candidate.msMedian || other.error.rmse < candidate.error.rmse;
            return noWorse && better;
        });
    }
}

std::optional<Speedup> specializationSpeedup(const SceneResult &result)
{
    std::optional<double> full, specialized;
    for (const PointResult &point : result.points) {
        if (point.point.knob != Knob::Shader)
            continue;
        (point.point.specialize ? specialized : full) = point.msMedian;
    }
    if (!full || !specialized)
        return std::nullopt;
    return Speedup {*full, *specialized};
}

std::string benchCsv(const std::vector<SceneResult> &results)
{
    std::string csv = "scene,knob,value,ms_median,rmse,psnr,fraction_over_1_255,pareto\n";
    for (const SceneResult &result : results) {
        for (const PointResult &point : result.points) {
            csv += csvField(result.name) + "," + knobName(point.point.knob) + "," + csvField(point.point.value) + ","
                + formatted("%.3f", point.msMedian) + "," + formatted("%.6g", point.error.rmse) + ","
                + psnrText(point.error.psnr, "%.3f") + "," + formatted("%.6f", point.error.fractionOver) + ","
                + (point.pareto ? "1" : "0") + "\n";
        }
    }
    return csv;
}

std::string benchMarkdown(const std::vector<SceneResult> &results, const std::string &machine)
{
    std::ostringstream md;
    md << "# raytrace --bench: what accuracy costs\n\n"
       << "Machine: " << machine << ".\n\n"
       << "Each knob is swept on its own from the scene's settings. Time: the median of the timed rounds per "
          "frame (draw to the end of the readback; the CPU tracer: one whole render), after one warm-up frame, "
          "every variant of a scene interleaved round by round (one frame each per round). Error: against a converged "
          "CPU reference at the "
          "bench size (a reduced resolution is first scaled up to it bilinearly, as the window shows it). "
          "Pareto: no other point of the scene is both faster and more accurate.\n";
    for (const SceneResult &result : results) {
        md << "\n## " << result.name << " (`" << result.path << "`, " << result.width << "x" << result.height << ", "
           << result.rounds << " rounds)\n\n"
           << "- Scene settings: " << describeSettings(result.sceneSettings, result.areaLights) << ".\n"
           << "- Converged reference (CPU, double precision): " << describeSettings(result.converged, result.areaLights)
           << "; rendered in " << formatted("%.1f", result.referenceMs / 1000.0) << " s.\n";
        std::vector<double> baselineMs;
        for (const PointResult &point : result.points) {
            const BenchPoint &p = point.point;
            if (p.isSceneSetting && p.tracer == Tracer::Glsl && p.specialize && p.width == result.width
                && p.height == result.height)
                baselineMs.push_back(point.msMedian);
        }
        if (baselineMs.size() > 1) {
            const auto [fastest, slowest] = std::minmax_element(baselineMs.begin(), baselineMs.end());
            md << "- The scene's own settings, timed once in each knob's sweep: " << formatted("%.1f", *fastest)
               << " to " << formatted("%.1f", *slowest) << " ms per frame (their spread is this run's timing noise).\n";
        }
        if (const auto speedup = specializationSpeedup(result)) {
            md << "- **Specialised vs full shader:** full " << formatted("%.1f", speedup->fullMs) << " ms, specialised "
               << formatted("%.1f", speedup->specializedMs) << " ms per frame: " << formatted("%.2f", speedup->ratio())
               << "x (interleaved, the same image).\n";
        }
        if (result.floatVsDouble) {
            double glslMs = 0.0, cpuMs = 0.0;
            for (const PointResult &point : result.points) {
                if (point.point.knob == Knob::Precision)
                    (point.point.tracer == Tracer::Glsl ? glslMs : cpuMs) = point.msMedian;
            }
            md << "- **Float vs double at the scene's settings** (GLSL against the CPU reference, the error of "
                  "float precision alone): RMSE "
               << formatted("%.3g", result.floatVsDouble->rmse) << ", PSNR "
               << psnrText(result.floatVsDouble->psnr, "%.1f") << " dB, "
               << formatted("%.2f", 100.0 * result.floatVsDouble->fractionOver)
               << "% of pixels off by more than 1/255; GLSL " << formatted("%.1f", glslMs) << " ms vs CPU "
               << formatted("%.0f", cpuMs) << " ms per frame (the CPU takes " << formatted("%.2f", cpuMs / glslMs)
               << "x the GLSL time).\n";
        }
        for (const SkippedKnob &skipped : result.skipped)
            md << "- Not swept: " << knobName(skipped.knob) << " (" << skipped.reason << ").\n";
        md << "\n| knob | value | ms/frame | RMSE | PSNR (dB) | pixels off > 1/255 | Pareto |\n"
           << "| --- | ---: | ---: | ---: | ---: | ---: | :---: |\n";
        for (const PointResult &point : result.points) {
            md << "| " << knobName(point.point.knob) << " | "
               << (point.point.isSceneSetting ? "**" + point.point.value + "** (scene)" : point.point.value) << " | "
               << formatted("%.1f", point.msMedian) << " | " << formatted("%.3g", point.error.rmse) << " | "
               << psnrText(point.error.psnr, "%.1f") << " | " << formatted("%.1f", 100.0 * point.error.fractionOver)
               << "% | " << (point.pareto ? "yes" : "") << " |\n";
        }
    }
    return md.str();
}

void writeTextFile(const std::string &path, const std::string &text)
{
    std::ofstream file(path, std::ios::binary);
    file << text;
    file.close();
    if (!file)
        throw std::runtime_error("cannot write " + path);
}

} // namespace rt
