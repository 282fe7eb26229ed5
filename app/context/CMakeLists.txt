add_library(rt_context STATIC HeadlessContext.cpp EglContext.cpp OsMesaContext.cpp QtContext.cpp)
target_include_directories(rt_context PUBLIC ${CMAKE_SOURCE_DIR}/app)
# OSMesa before anything that brings libGL: the backend resolves every call through
# OSMesaGetProcAddress anyway, so link order cannot misroute it.
target_link_libraries(rt_context PRIVATE PkgConfig::OSMESA OpenGL::EGL rt_glcore Qt5::Gui rt_warnings)
