#include "scene/FrameView.h"

#include <array>
#include <utility>

namespace rt {

namespace {

constexpr std::array<std::pair<FrameView, const char *>, 5> viewNames {{
    {FrameView::Shaded, "shaded"},
    {FrameView::Heatmap, "heatmap"},
    {FrameView::Normals, "normals"},
    {FrameView::Depth, "depth"},
    {FrameView::ObjectId, "id"},
}};

} // namespace

std::string frameViewName(FrameView view)
{
    for (const auto &[each, name] : viewNames) {
        if (each == view)
            return name;
    }
    return "shaded";
}

std::optional<FrameView> frameViewFromName(const std::string &name)
{
    for (const auto &[view, each] : viewNames) {
        if (name == each)
            return view;
    }
    return std::nullopt;
}

} // namespace rt
