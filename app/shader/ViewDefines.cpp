#include "shader/ViewDefines.h"

namespace rt {

std::string viewDefines(FrameView view)
{
    switch (view) {
    case FrameView::Shaded:
        return {};
    case FrameView::Heatmap:
        return "#define VIEW_HEATMAP\n";
    case FrameView::Normals:
        return "#define VIEW_NORMALS\n";
    case FrameView::Depth:
        return "#define VIEW_DEPTH\n";
    case FrameView::ObjectId:
        return "#define VIEW_OBJECT_ID\n";
    }
    return {};
}

} // namespace rt
