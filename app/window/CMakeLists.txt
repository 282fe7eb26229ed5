# The RayWindow: the interactive QOpenGLWindow on the one GL renderer, with its pure
# parts (orbit camera, resolution governor, scene browser, animation clock) apart from Qt's GUI
# so tests reach them. The window reads scenes through scene/ only, never through cli/.
add_library(rt_window STATIC
  AnimationClock.cpp KeyMaterials.cpp OrbitCamera.cpp ResolutionGovernor.cpp SceneWatcher.cpp SceneBrowser.cpp
  BackgroundSceneLoader.cpp AccuracyPanel.cpp RayWindow.cpp RayWindowKeys.cpp RayWindowOverlay.cpp RayWindowViews.cpp
  RayWindowSplit.cpp RayWindowAccuracy.cpp RayTreePick.cpp RayTreePanel.cpp RayWindowRayTree.cpp TracerFormat.cpp
  WindowMain.cpp)
target_include_directories(rt_window PUBLIC ${CMAKE_SOURCE_DIR}/app)
target_link_libraries(rt_window PUBLIC rt_gl rt_raytree rt_scene rt_motion rt_image rt_ui rt_views Qt5::Gui Qt5::Concurrent PRIVATE rt_warnings)
