# The GLSL sources are compiled into the programs as Qt resources (:/shaders/...), so a
# binary runs from anywhere; the tests read the very same files.
add_library(rt_shader_resources STATIC shaders.qrc)
set_target_properties(rt_shader_resources PROPERTIES AUTORCC ON)
target_link_libraries(rt_shader_resources PUBLIC Qt5::Core)
