# The raytrace program: one library per folder, each with one job, and main.cpp on top.
#   platform/  what the operating system provides: isolated work (a child process), system facts
#   program/   where the bundled data is (installed or the source tree), the version
#   image/     Image type, OpenImageIO file access, image comparison
#   skybox/    finds and reads the six cube-map faces (shared with bounce_demo)
#   scene/     scene model and the JSON loader that validates it
#   meshgen/   meshes the project makes itself (icosphere, torus knot, rounded cube) and OBJ text
#   motion/    moving scenes: the ball physics (shared with bounce_demo), the scene at a time
#   hierarchy/ the bounding volume hierarchy over the scene's objects (built on the CPU)
#   context/   headless GL context providers: EGL surfaceless, OSMesa, Qt's offscreen surface
#   glcore/    the GL layer both programs share: function table, GlError, owned GL
#              objects, programs, framebuffer, readback
#   gl/        the one GL renderer (scene buffers, the ray-tracing pass, accumulation)
#   shader/    scene features -> shader defines, glsl.frag source assembly
#   reference/ CPU reference tracer in double precision
#   raytree/   one pixel's ray tree drawn over a picture and printed (--explain)
#   views/     the teaching views' data as pictures (heatmap ramp and totals, normals, depth, id)
#   cli/       the command-line contract (render, reference, stats)
#   ui/        what both windows draw over their frame: key table with F1 help, overlay text, UI language
#   window/    RayWindow, the interactive QOpenGLWindow
#   bench/     raytrace --bench: accuracy knobs against time per frame
foreach(module platform program image skybox scene meshgen motion hierarchy context glcore shader gl reference raytree views cli ui window bench)
  add_subdirectory(${module})
endforeach()

add_executable(raytrace main.cpp)
target_link_libraries(raytrace PRIVATE rt_cli rt_window rt_bench rt_program rt_platform Qt5::Core rt_warnings)
install(TARGETS raytrace RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
