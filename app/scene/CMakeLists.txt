# The scene model, the JSON loader that validates it and the OBJ reader of its meshes
# (ObjFile, through tinyobjloader), and the built-in scene (scenes/default.json compiled in as
# a resource) with the sample-scene folder; what a frame shows (FrameView), which effects
# it traces (Effects), and the triangles the GPU traces (TracedTriangles).
add_library(rt_scene STATIC Effects.cpp FrameView.cpp KeptView.cpp ObjFile.cpp Scene.cpp SceneLoader.cpp MeshCache.cpp TracedTriangles.cpp TriangleList.cpp BuiltinScene.cpp scenes.qrc)
set_target_properties(rt_scene PROPERTIES AUTORCC ON)
target_include_directories(rt_scene PUBLIC ${CMAKE_SOURCE_DIR}/app)
target_link_libraries(rt_scene PUBLIC rt_image rt_skybox glm::glm Qt5::Core PRIVATE rt_program rt_warnings
  tinyobjloader::tinyobjloader_double)
