# The teaching views' raw data (scene/FrameView.h) made into pictures: the heatmap's colour
# ramp and totals, normals, depth and object-id colours. Shared by the window and --render.
add_library(rt_views STATIC ViewColours.cpp)
target_include_directories(rt_views PUBLIC ${CMAKE_SOURCE_DIR}/app)
target_link_libraries(rt_views PUBLIC rt_image rt_scene glm::glm PRIVATE rt_warnings)
