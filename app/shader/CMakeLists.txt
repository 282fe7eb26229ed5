add_library(rt_shader STATIC EffectMask.cpp ShaderFeatures.cpp ShaderSource.cpp ViewDefines.cpp)
target_include_directories(rt_shader PUBLIC ${CMAKE_SOURCE_DIR}/app)
target_link_libraries(rt_shader PUBLIC rt_scene rt_shader_resources Qt5::Core PRIVATE rt_warnings)
