# The RayWindow: the interactive QOpenGLWindow on the one GL renderer, with its pure
# parts (orbit camera, resolution governor, animation clock) apart from Qt's GUI so tests reach them.
add_library(rt_window STATIC
  AnimationClock.cpp KeyMaterials.cpp OrbitCamera.cpp ResolutionGovernor.cpp SceneWatcher.cpp BackgroundSceneLoader.cpp RayWindow.cpp WindowMain.cpp)
target_include_directories(rt_window PUBLIC ${CMAKE_SOURCE_DIR}/app)
target_link_libraries(rt_window PUBLIC rt_cli rt_gl rt_motion Qt5::Gui Qt5::Concurrent PRIVATE rt_warnings)
