# Motion: the ball's exact physics (shared with bounce_demo) and the scene at a time,
# which the GLSL renderer's callers, the CPU reference and the window all trace.
add_library(rt_motion STATIC BallPhysics.cpp SceneAtTime.cpp)
target_include_directories(rt_motion PUBLIC ${CMAKE_SOURCE_DIR}/app)
target_link_libraries(rt_motion PUBLIC rt_scene glm::glm PRIVATE rt_warnings)
