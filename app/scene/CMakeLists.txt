add_library(rt_scene STATIC Effects.cpp FrameView.cpp Scene.cpp SceneLoader.cpp)
target_include_directories(rt_scene PUBLIC ${CMAKE_SOURCE_DIR}/app)
target_link_libraries(rt_scene PUBLIC rt_image rt_skybox glm::glm Qt5::Core PRIVATE rt_warnings)
