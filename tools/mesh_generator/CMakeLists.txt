# mesh_generator: the sample scenes' OBJ files (scenes/meshes/), made from app/meshgen; a
# tool of the project's data, not installed.
add_executable(mesh_generator main.cpp)
target_link_libraries(mesh_generator PRIVATE rt_meshgen rt_warnings)
