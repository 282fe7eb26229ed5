# bounce_demo: the bouncing ball of the design document §2-§3 in fixed-function GL.
#   rt_bounce        everything but main(): materials, mesh, sky, scene,
#                    headless renderer, window (the tests link it)
#   bounce_demo      the program (build/bin/bounce_demo)
# The ball's physics is app/motion's (rt_motion), which the ray tracer's moving scenes share.
# No OpenGL::GL on the link line for calls: every GL function is resolved through the
# drawing context (rt_glcore's table and FixedFunctionGl on top of it), see FixedFunctionGl.h.
add_library(rt_bounce STATIC
  BounceScene.cpp
  BounceWindow.cpp
  FixedFunctionGl.cpp
  HeadlessRender.cpp
  Materials.cpp
  SkyBox.cpp
  SphereMesh.cpp)
target_include_directories(rt_bounce PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rt_bounce PUBLIC rt_motion rt_glcore rt_context rt_skybox rt_image rt_ui Qt5::Gui glm::glm PRIVATE rt_warnings)

add_executable(bounce_demo main.cpp)
target_link_libraries(bounce_demo PRIVATE rt_bounce rt_program rt_warnings)
install(TARGETS bounce_demo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
