# The GL layer both programs share: the function table and GlError, owned GL objects,
# programs, the off-screen framebuffer, the readback and the OpenGL version the tracer
# needs (no scene, no shader text).
add_library(rt_glcore STATIC GlFunctions.cpp GlProgram.cpp GlVersion.cpp Framebuffer.cpp Readback.cpp)
target_include_directories(rt_glcore PUBLIC ${CMAKE_SOURCE_DIR}/app)
target_link_libraries(rt_glcore PUBLIC rt_image PRIVATE rt_warnings)
