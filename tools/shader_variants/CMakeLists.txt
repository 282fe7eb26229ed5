# shader_variants: the covering set of the ray-tracing programs (every pair of the feature
# table's effects, each view, each effect off) written out for a GLSL validator; CI's
# portability check (tests/validate_shader_variants.sh). A tool of the tests, not installed.
add_library(rt_shader_variants STATIC ShaderVariants.cpp)
target_include_directories(rt_shader_variants PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rt_shader_variants PUBLIC rt_shader PRIVATE rt_warnings)

add_executable(shader_variants main.cpp)
target_link_libraries(shader_variants PRIVATE rt_shader_variants rt_shader rt_warnings)
