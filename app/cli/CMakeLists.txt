add_library(rt_cli STATIC CliModes.cpp CommandLine.cpp ExplainCommand.cpp FramePattern.cpp PixelArgument.cpp RenderCommands.cpp)
target_include_directories(rt_cli PUBLIC ${CMAKE_SOURCE_DIR}/app)
target_link_libraries(rt_cli PUBLIC rt_gl rt_context rt_reference rt_raytree rt_views rt_scene rt_motion rt_image rt_program Qt5::Core PRIVATE rt_ui rt_warnings)
