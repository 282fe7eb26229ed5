# The raytrace program: one library per folder, each with one job, and main.cpp on top.
#   program/   where the bundled data is (installed or the source tree), the version
#   image/     Image type, OpenImageIO file access, image comparison
#   skybox/    finds and reads the six cube-map faces (shared with bounce_demo)
#   scene/     scene model and the JSON loader that validates it
#   context/   headless GL context providers: EGL surfaceless and OSMesa
#   gl/        the one GL renderer (shader program, scene buffers, FBO, readback)
#   shader/    scene features -> shader defines, glsl.frag source assembly
#   reference/ CPU reference tracer in double precision
#   cli/       the command-line contract (render, reference, stats)
#   window/    RayWindow, the interactive QOpenGLWindow
#   bench/     raytrace --bench: accuracy knobs against time per frame
# While the project is being assembled a folder joins the build once it has its CMakeLists.txt.
foreach(module program image skybox scene context shader gl reference cli window bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()

add_executable(raytrace main.cpp)
target_link_libraries(raytrace PRIVATE rt_cli rt_window rt_bench rt_program Qt5::Core rt_warnings)
install(TARGETS raytrace RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
