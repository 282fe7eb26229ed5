# The scene model, the JSON loader that validates it, and the built-in scene (scenes/default.json
# compiled in as a resource) with the sample-scene folder.
add_library(rt_scene STATIC Scene.cpp SceneLoader.cpp BuiltinScene.cpp scenes.qrc)
set_target_properties(rt_scene PROPERTIES AUTORCC ON)
target_include_directories(rt_scene PUBLIC ${CMAKE_SOURCE_DIR}/app)
target_link_libraries(rt_scene PUBLIC rt_image rt_skybox glm::glm Qt5::Core PRIVATE rt_program rt_warnings)
