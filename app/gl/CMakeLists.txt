add_library(rt_gl STATIC SceneBuffers.cpp RayRenderer.cpp)
target_include_directories(rt_gl PUBLIC ${CMAKE_SOURCE_DIR}/app)
target_link_libraries(rt_gl PUBLIC rt_glcore rt_scene rt_hierarchy rt_shader PRIVATE Threads::Threads rt_warnings)
