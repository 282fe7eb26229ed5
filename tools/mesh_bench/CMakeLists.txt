# mesh_bench: the frame time of a glass mesh of about 100 000 triangles over the showcase
# floor (docs/performance.md, "Triangles"); a measurement, not a test. Its meshes are the
# ones the tests make in code (tests/support/TestMeshes).
add_executable(mesh_bench main.cpp)
target_link_libraries(mesh_bench PRIVATE rt_gl rt_context rt_scene rt_test_support rt_warnings)
target_compile_definitions(mesh_bench PRIVATE RT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
