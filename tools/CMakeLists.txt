# Small tools for the project's documentation and data, built with it, not installed.
add_subdirectory(frame_strip)
add_subdirectory(mesh_generator)
add_subdirectory(shader_variants)
