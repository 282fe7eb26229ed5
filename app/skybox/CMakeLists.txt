add_library(rt_skybox STATIC SkyboxLoader.cpp)
target_link_libraries(rt_skybox PUBLIC rt_image PRIVATE rt_warnings)
target_compile_definitions(rt_skybox PRIVATE RT_SOURCE_SKYBOX_DIR="${RT_SOURCE_DATA_DIR}/skyboxes")
