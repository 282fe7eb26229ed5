# The ray tree of one pixel (reference/RayTreeRecorder) made visible: as the 3D segments
# drawn over a picture through the camera shown (the window and --render --ray-tree share
# the painter), and as text for --explain (a table, JSON).
add_library(rt_raytree STATIC RayLabels.cpp RaySegments.cpp ViewProjection.cpp RayTreePainter.cpp RayTreeTable.cpp
  RayTreeJson.cpp)
target_include_directories(rt_raytree PUBLIC ${CMAKE_SOURCE_DIR}/app)
target_link_libraries(rt_raytree PUBLIC rt_reference rt_scene rt_image Qt5::Gui PRIVATE rt_warnings)
