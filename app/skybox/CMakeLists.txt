add_library(rt_skybox STATIC SkyboxLoader.cpp)
target_link_libraries(rt_skybox PUBLIC rt_image PRIVATE rt_program rt_warnings)
