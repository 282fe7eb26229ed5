#include "cli/CliModes.h"

#include <algorithm>

namespace rt {

bool CliMode::takes(const std::string &option) const
{
    return std::find(options.begin(), options.end(), option) != options.end();
}

const std::vector<CliMode> &cliModes()
{
    using Kind = CliMode::Kind;
    // --time, --sequence, --view, --effects-off and --camera say what to trace: both
    // tracers take them. The bench's sweeps choose their own scenes, sizes and views.
    static const std::vector<CliMode> modes {
        {Kind::Help, "--help", "raytrace --help", {"help"}, {"help"}, 0},
        {Kind::Version, "--version", "raytrace --version", {"version"}, {"version"}, 0},
        {Kind::BenchMesh, "--bench --mesh", "raytrace --bench --mesh", {"bench", "mesh"},
            {"bench", "mesh", "triangles", "load", "no-povray", "out", "size", "rounds", "backend"}, 0},
        {Kind::BenchScaling, "--bench --scaling", "raytrace --bench --scaling", {"bench", "scaling"},
            {"bench", "scaling", "counts", "no-povray", "out", "size", "rounds", "backend"}, 0},
        {Kind::Bench, "--bench", "raytrace --bench SCENE...", {"bench"},
            {"bench", "out", "size", "rounds", "knobs", "backend"}, -1},
        {Kind::BallField, "--ball-field", "raytrace --ball-field N -o OUT.json", {"ball-field"},
            {"ball-field", "output"}, 0},
        {Kind::Explain, "--explain", "raytrace --explain X,Y [SCENE]", {"explain"},
            {"explain", "size", "camera", "time", "json"}, 1},
        {Kind::Render, "--render", "raytrace --render SCENE -o OUT --size WxH", {"render"},
            {"render", "output", "size", "backend", "frames", "stats", "no-specialize", "view", "effects-off", "camera",
                "time", "sequence", "ray-tree"},
            0},
        {Kind::Reference, "--reference", "raytrace --reference SCENE -o OUT --size WxH", {"reference"},
            {"reference", "output", "size", "frames", "stats", "threads", "view", "effects-off", "camera", "time",
                "sequence", "ray-tree"},
            0},
        {Kind::Window, "the window (raytrace [SCENE])", "raytrace [SCENE]", {}, {"lang", "no-specialize"}, 1},
    };
    return modes;
}

bool isModeSelector(const std::string &option)
{
    const std::vector<CliMode> &modes = cliModes();
    return std::any_of(modes.begin(), modes.end(), [&](const CliMode &mode) {
        return std::find(mode.selectors.begin(), mode.selectors.end(), option) != mode.selectors.end();
    });
}

} // namespace rt
