// Which options each mode of raytrace takes (docs/cli.md, "Which options each mode
// takes"): the one table that the parser checks a command line against, that --help
// prints and that tests/test_cli_modes walks. An option a mode does not list is refused
// in that mode (exit 2, one message naming the option and the mode), so no option is
// taken and then ignored.
#pragma once

#include <string>
#include <vector>

namespace rt {

struct CliMode {
    enum class Kind { Window, Render, Reference, Bench, BenchScaling, BenchMesh, BallField, Explain, Help, Version };
    Kind kind;
    // How messages name the mode: "the window (raytrace [SCENE])", "--bench --scaling".
    std::string name;
    // The command as --help shows it, required options included.
    std::string synopsis;
    // The options that choose this mode (long names); every one of them is given.
    std::vector<std::string> selectors;
    // Every option the mode takes (long names), its selectors first.
    std::vector<std::string> options;
    // The SCENE arguments it takes after the options: 0, 1, or -1 for any number.
    int maxScenes;

    bool takes(const std::string &option) const;
};

// The modes in the order they are chosen: the first whose selectors are all given.
// The window, with no selectors, comes last.
const std::vector<CliMode> &cliModes();

// The mode of a command line, from whether each long option name is given.
template<typename IsSet> const CliMode &chooseCliMode(IsSet isSet)
{
    for (const CliMode &mode : cliModes()) {
        bool all = true;
        for (const std::string &selector : mode.selectors)
            all = all && isSet(selector);
        if (all)
            return mode;
    }
    return cliModes().back();
}

// Whether the option chooses some mode (--render, --bench, --scaling, --help, ...).
bool isModeSelector(const std::string &option);

} // namespace rt
