# One Qt Test executable per module, named test_<module>, run by ctest.
# Each test gets a scratch folder for images of failed comparisons:
#   build/test-output/<test>/  (rendered, expected and difference images)
add_library(rt_test_support STATIC support/TestSupport.cpp support/TestMeshes.cpp)
target_include_directories(rt_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rt_test_support PUBLIC rt_image rt_scene Qt5::Core Qt5::Test PRIVATE rt_meshgen rt_warnings)
target_compile_definitions(rt_test_support PRIVATE
  RT_SOURCE_DIR="${CMAKE_SOURCE_DIR}" RT_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")

function(rt_add_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS;ENVIRONMENT" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE rt_test_support rt_warnings ${T_LIBS})
  add_test(NAME ${name} COMMAND ${name})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  set_tests_properties(${name} PROPERTIES TIMEOUT ${T_TIMEOUT}
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;RT_TEST_NAME=${name};${T_ENVIRONMENT}")
endfunction()

# --- the documentation: README.zh-CN.md keeps step with README.md; the layout, the docs
# index and the links name what the tree holds; no picture carries a machine's path
rt_add_test(test_readme_translation SOURCES test_readme_translation.cpp)
rt_add_test(test_documentation SOURCES test_documentation.cpp)

# --- the system interface (app/platform): isolated work and its fallback, system facts
rt_add_test(test_platform SOURCES test_platform.cpp LIBS rt_platform)
if(RT_PLATFORM STREQUAL "posix")
  target_compile_definitions(test_platform PRIVATE RT_PLATFORM_CHILD_PROCESS=1)
endif()

# --- images (app/image): comparison, files
rt_add_test(test_image_compare SOURCES test_image_compare.cpp)
rt_add_test(test_image_file SOURCES test_image_file.cpp)
rt_add_test(test_frame_strip SOURCES test_frame_strip.cpp)

# --- shader features and source assembly (app/shader)
rt_add_test(test_shader_features SOURCES test_shader_features.cpp LIBS rt_shader)
# The covering set of programs (tools/shader_variants) and CI's portability check of its
# GLSL with Khronos' reference compiler, glslangValidator, in every GLSL version the
# shaders are written for.
rt_add_test(test_shader_variants SOURCES test_shader_variants.cpp LIBS rt_shader_variants)
add_test(NAME validate_shader_variants
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/validate_shader_variants.sh $<TARGET_FILE:shader_variants>
    ${CMAKE_BINARY_DIR}/test-output/validate_shader_variants)
set_tests_properties(validate_shader_variants PROPERTIES TIMEOUT 300)

# --- scene loader: validation and refusals (app/scene)
rt_add_test(test_scene_loader SOURCES test_scene_loader.cpp LIBS rt_scene)
# the OBJ files of its meshes (app/scene/ObjFile)
rt_add_test(test_obj_file SOURCES test_obj_file.cpp LIBS rt_scene)

# --- generated meshes (app/meshgen): closed, outward, analytic volumes, OBJ text
rt_add_test(test_meshgen SOURCES test_meshgen.cpp LIBS rt_meshgen rt_scene)

# --- the CPU reference tracer (app/reference): intersections, optics, lookups, light sampling, the tracer
rt_add_test(test_reference_sphere_intersection SOURCES test_reference_sphere_intersection.cpp LIBS rt_reference)
rt_add_test(test_reference_plane_intersection SOURCES test_reference_plane_intersection.cpp LIBS rt_reference)
rt_add_test(test_reference_triangle_intersection SOURCES test_reference_triangle_intersection.cpp LIBS rt_reference)
rt_add_test(test_reference_triangle_surface SOURCES test_reference_triangle_surface.cpp LIBS rt_reference)
rt_add_test(test_reference_triangle_hierarchy SOURCES test_reference_triangle_hierarchy.cpp LIBS rt_reference)
rt_add_test(test_reference_optics SOURCES test_reference_optics.cpp LIBS rt_reference)
rt_add_test(test_reference_skybox_lookup SOURCES test_reference_skybox_lookup.cpp LIBS rt_reference)
rt_add_test(test_reference_texture_lookup SOURCES test_reference_texture_lookup.cpp LIBS rt_reference)
rt_add_test(test_reference_light_sampling SOURCES test_reference_light_sampling.cpp LIBS rt_reference)
rt_add_test(test_reference_tracer SOURCES test_reference_tracer.cpp LIBS rt_reference)

# --- the GL layer both programs share (app/glcore): errors, framebuffer, readback
rt_add_test(test_glcore SOURCES test_glcore.cpp LIBS rt_glcore rt_context)
# which OpenGL the tracer accepts (app/glcore/GlVersion)
rt_add_test(test_gl_version SOURCES test_gl_version.cpp LIBS rt_glcore)

# --- the GL renderer (app/gl), analytic checks
rt_add_test(test_ray_renderer SOURCES test_ray_renderer.cpp LIBS rt_gl rt_context rt_scene rt_reference)
# the teaching views (heatmap, normals, depth, object id): GLSL data against the CPU reference's
rt_add_test(test_frame_views SOURCES test_frame_views.cpp LIBS rt_gl rt_context rt_reference rt_views rt_scene)
# the effect toggles (reflection, refraction, shadows, local term off): GLSL against the CPU reference
rt_add_test(test_effect_toggles SOURCES test_effect_toggles.cpp LIBS rt_gl rt_context rt_reference rt_shader rt_scene)

# --- moving scenes (app/motion): the scene at a time; traced by both tracers
rt_add_test(test_scene_at_time SOURCES test_scene_at_time.cpp LIBS rt_motion)
rt_add_test(test_moving_scene_render SOURCES test_moving_scene_render.cpp
  LIBS rt_gl rt_context rt_reference rt_motion rt_scene)

# --- the command line (app/cli), run as a separate process
rt_add_test(test_cli SOURCES test_cli.cpp)
add_dependencies(test_cli raytrace)
target_compile_definitions(test_cli PRIVATE RT_RAYTRACE_BINARY="$<TARGET_FILE:raytrace>")
# Every (mode, option) pair of --help against the mode table (app/cli/CliModes.h)
rt_add_test(test_cli_modes SOURCES test_cli_modes.cpp LIBS rt_cli)
add_dependencies(test_cli_modes raytrace)
target_compile_definitions(test_cli_modes PRIVATE RT_RAYTRACE_BINARY="$<TARGET_FILE:raytrace>")

# --- every sample scene on a second GL implementation: zink over lavapipe against llvmpipe
# Qt Test's watchdog (5 minutes a test function, all its rows together) would stop the
# twelve scenes' two renders each on a busy machine; ctest's TIMEOUT still bounds it.
rt_add_test(test_gl_implementations SOURCES test_gl_implementations.cpp TIMEOUT 900
  ENVIRONMENT QTEST_FUNCTION_TIMEOUT=900000)
add_dependencies(test_gl_implementations raytrace)
target_compile_definitions(test_gl_implementations PRIVATE RT_RAYTRACE_BINARY="$<TARGET_FILE:raytrace>")

# --- every sample scene: GLSL vs CPU reference, EGL vs OSMesa, specialised vs full
rt_add_test(test_sample_scenes SOURCES test_sample_scenes.cpp LIBS rt_gl rt_context rt_reference rt_scene TIMEOUT 600)

# --- skyboxes: the loader (app/skybox) and the generator of the bundled images (skyboxes/generator)
rt_add_test(test_skybox_loader SOURCES test_skybox_loader.cpp LIBS rt_skybox)
rt_add_test(test_skybox_generator SOURCES test_skybox_generator.cpp LIBS rt_skygen rt_skybox)

# --- the bounding hierarchy (app/hierarchy)
rt_add_test(test_bounding_hierarchy SOURCES test_bounding_hierarchy.cpp LIBS rt_hierarchy)
rt_add_test(test_traced_triangles SOURCES test_traced_triangles.cpp LIBS rt_scene)

# --- the RayWindow's pure parts (app/window): orbit camera, frame-time governor, watcher,
# scene browser
rt_add_test(test_orbit_camera SOURCES test_orbit_camera.cpp LIBS rt_window)
rt_add_test(test_resolution_governor SOURCES test_resolution_governor.cpp LIBS rt_window)
rt_add_test(test_scene_watcher SOURCES test_scene_watcher.cpp LIBS rt_window)
rt_add_test(test_background_scene_loader SOURCES test_background_scene_loader.cpp LIBS rt_window)
rt_add_test(test_animation_clock SOURCES test_animation_clock.cpp LIBS rt_window)
rt_add_test(test_scene_browser SOURCES test_scene_browser.cpp LIBS rt_window)
rt_add_test(test_accuracy_panel SOURCES test_accuracy_panel.cpp LIBS rt_window)

# --- what both windows draw over their frame (app/ui): the key table and its F1 help,
# the frame rate, the Chinese translation
rt_add_test(test_key_bindings SOURCES test_key_bindings.cpp LIBS rt_ui)
rt_add_test(test_frame_rate_meter SOURCES test_frame_rate_meter.cpp LIBS rt_ui)
rt_add_test(test_translations SOURCES test_translations.cpp LIBS rt_ui)
string(JOIN "|" rt_translated_dirs ${RT_TRANSLATED_DIRS})
target_compile_definitions(test_translations PRIVATE RT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  RT_LUPDATE="$<TARGET_FILE:Qt5::lupdate>" RT_TRANSLATED_DIRS="${rt_translated_dirs}")

# --- bounce_demo: physics, materials, mesh and scene state (no GL), then the frames
rt_add_test(test_bounce_physics SOURCES test_bounce_physics.cpp LIBS rt_bounce)
rt_add_test(test_bounce_materials SOURCES test_bounce_materials.cpp LIBS rt_bounce)
rt_add_test(test_bounce_sphere_mesh SOURCES test_bounce_sphere_mesh.cpp LIBS rt_bounce)
rt_add_test(test_bounce_scene SOURCES test_bounce_scene.cpp LIBS rt_bounce)
rt_add_test(test_bounce_skybox SOURCES test_bounce_skybox.cpp LIBS rt_bounce rt_reference)
rt_add_test(test_bounce_render SOURCES test_bounce_render.cpp test_bounce_support.h LIBS rt_bounce)
rt_add_test(test_bounce_cli SOURCES test_bounce_cli.cpp)
add_dependencies(test_bounce_cli bounce_demo)
target_compile_definitions(test_bounce_cli PRIVATE RT_BOUNCE_DEMO_BINARY="$<TARGET_FILE:bounce_demo>")
# The window needs an X server: the test runs under xvfb-run with Qt's xcb platform,
# searching a free display from 170 up (its own start, so parallel tests do not race).
add_executable(test_bounce_window test_bounce_window.cpp test_bounce_support.h)
target_link_libraries(test_bounce_window PRIVATE rt_test_support rt_warnings rt_bounce)
add_test(NAME test_bounce_window
  COMMAND xvfb-run -a -n 170 -s "-screen 0 1280x720x24" $<TARGET_FILE:test_bounce_window>)
set_tests_properties(test_bounce_window PROPERTIES TIMEOUT 300
  ENVIRONMENT "QT_QPA_PLATFORM=xcb;RT_TEST_NAME=test_bounce_window")

# --- raytrace --bench (app/bench): a tiny sweep, its CSV, Pareto flags and plot
rt_add_test(test_bench SOURCES test_bench.cpp LIBS rt_bench)
# --- raytrace --bench --scaling: generated scenes, the POV-Ray export (render checks skip
# without povray), the sweep's rows, table and plot
rt_add_test(test_scaling_scene SOURCES test_scaling_scene.cpp LIBS rt_bench)
rt_add_test(test_povray_export SOURCES test_povray_export.cpp LIBS rt_bench rt_meshgen)
rt_add_test(test_scaling_sweep SOURCES test_scaling_sweep.cpp LIBS rt_bench)
# --- raytrace --bench --mesh: the generated glass mesh, end to end, beside POV-Ray
rt_add_test(test_mesh_bench SOURCES test_mesh_bench.cpp LIBS rt_bench)

# --- install rules and data found beside the prefix (packaging/, app/program)
rt_add_test(test_install SOURCES test_install.cpp)
add_dependencies(test_install raytrace bounce_demo)
target_compile_definitions(test_install PRIVATE RT_CMAKE_COMMAND="${CMAKE_COMMAND}" RT_BUILD_DIR="${CMAKE_BINARY_DIR}"
  RT_PROJECT_VERSION="${PROJECT_VERSION}" RT_RAYTRACE_BINARY="$<TARGET_FILE:raytrace>"
  RT_BOUNCE_DEMO_BINARY="$<TARGET_FILE:bounce_demo>")

# --- the RayWindow in a real window (app/window), under Xvfb; the test starts openbox
# itself (fullscreen needs a window manager). Run twice: at scale 1, and at a device
# pixel ratio of 2 (logical pixels to the camera, device pixels to the shader). Each run
# has its own Xvfb: -a searches a free display from -n up, a start of its own per run
# so that runs in parallel do not race for one display.
add_executable(test_ray_window test_ray_window.cpp)
target_link_libraries(test_ray_window PRIVATE rt_test_support rt_warnings rt_window rt_context)
foreach(run IN ITEMS "test_ray_window;150;1" "test_ray_window_hidpi;160;2")
  list(GET run 0 name)
  list(GET run 1 display)
  list(GET run 2 scale)
  add_test(NAME ${name} COMMAND xvfb-run -a -n ${display} -s "-screen 0 1280x720x24" $<TARGET_FILE:test_ray_window>)
  set_tests_properties(${name} PROPERTIES TIMEOUT 600
    ENVIRONMENT "QT_QPA_PLATFORM=xcb;RT_TEST_NAME=${name};QT_SCALE_FACTOR=${scale}")
endforeach()

# --- the RayWindow's info overlay as drawn (what the painter laid out, and the pixels),
# under Xvfb at scale 1 (a budget of a 640x480 window); its own display search from 190 up.
add_executable(test_ray_window_overlay test_ray_window_overlay.cpp)
target_link_libraries(test_ray_window_overlay PRIVATE rt_test_support rt_warnings rt_window)
add_test(NAME test_ray_window_overlay
  COMMAND xvfb-run -a -n 190 -s "-screen 0 1280x720x24" $<TARGET_FILE:test_ray_window_overlay>)
set_tests_properties(test_ray_window_overlay PROPERTIES TIMEOUT 400
  ENVIRONMENT "QT_QPA_PLATFORM=xcb;RT_TEST_NAME=test_ray_window_overlay")

# --- the Qt headless backend (app/context/QtContext) against EGL, and its refusals; Qt's
# contexts need X: under Xvfb, its own display search from 200 up.
add_executable(test_qt_context test_qt_context.cpp)
target_link_libraries(test_qt_context PRIVATE rt_test_support rt_warnings rt_gl rt_context rt_scene Qt5::Gui)
add_dependencies(test_qt_context raytrace)
target_compile_definitions(test_qt_context PRIVATE RT_RAYTRACE_BINARY="$<TARGET_FILE:raytrace>")
add_test(NAME test_qt_context COMMAND xvfb-run -a -n 200 -s "-screen 0 1280x720x24" $<TARGET_FILE:test_qt_context>)
set_tests_properties(test_qt_context PROPERTIES TIMEOUT 600 ENVIRONMENT "QT_QPA_PLATFORM=xcb;RT_TEST_NAME=test_qt_context")

# --- OpenGL 4.1 core (glcore/GlVersion, GLSL 410): every sample scene headless and in the
# RayWindow on Mesa's 4.1 overrides against the 4.5 path, and the refusals below 4.1. Under
# Xvfb, its own display search from 210 up.
add_executable(test_gl41_core test_gl41_core.cpp)
target_link_libraries(test_gl41_core PRIVATE rt_test_support rt_warnings rt_window rt_context)
add_dependencies(test_gl41_core raytrace)
target_compile_definitions(test_gl41_core PRIVATE RT_RAYTRACE_BINARY="$<TARGET_FILE:raytrace>")
add_test(NAME test_gl41_core COMMAND xvfb-run -a -n 210 -s "-screen 0 1280x720x24" $<TARGET_FILE:test_gl41_core>)
set_tests_properties(test_gl41_core PROPERTIES TIMEOUT 600 ENVIRONMENT
  "QT_QPA_PLATFORM=xcb;RT_TEST_NAME=test_gl41_core;MESA_GL_VERSION_OVERRIDE=4.1;MESA_GLSL_VERSION_OVERRIDE=410")

# --- the RayWindow on a moving scene (app/window with app/motion), under Xvfb at scale 1;
# its own display search from 180 up. It runs raytrace --render --time for its reference.
add_executable(test_ray_window_animation test_ray_window_animation.cpp)
target_link_libraries(test_ray_window_animation PRIVATE rt_test_support rt_warnings rt_window)
add_dependencies(test_ray_window_animation raytrace)
target_compile_definitions(test_ray_window_animation PRIVATE RT_RAYTRACE_BINARY="$<TARGET_FILE:raytrace>")
add_test(NAME test_ray_window_animation
  COMMAND xvfb-run -a -n 180 -s "-screen 0 1280x720x24" $<TARGET_FILE:test_ray_window_animation>)
set_tests_properties(test_ray_window_animation PROPERTIES TIMEOUT 300
  ENVIRONMENT "QT_QPA_PLATFORM=xcb;RT_TEST_NAME=test_ray_window_animation")

# --- numerical stability: the shader's own functions against exact arithmetic, scene
# invariants rendered by both tracers, replay of every fuzzer finding (docs/numerical-stability.md)
rt_add_test(test_shader_numerics SOURCES test_shader_numerics.cpp LIBS rt_glcore rt_context rt_reference rt_shader rt_gl)
rt_add_test(test_scene_invariants SOURCES test_scene_invariants.cpp LIBS rt_gl rt_context rt_reference rt_scene TIMEOUT 600)
rt_add_test(test_fuzz_regressions SOURCES fuzz/test_fuzz_regressions.cpp fuzz/FuzzInputs.cpp LIBS rt_scene)

# --- differential testing: random scenes, both tracers, shrunk findings (docs/differential-testing.md)
add_library(rt_differential STATIC differential/SceneGenerator.cpp differential/SceneShrinker.cpp
  differential/DifferentialRun.cpp)
target_include_directories(rt_differential PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rt_differential PUBLIC rt_gl rt_context rt_reference rt_scene rt_image Qt5::Core
  PRIVATE rt_warnings)
add_executable(differential_tester differential/differential_tester.cpp)
target_link_libraries(differential_tester PRIVATE rt_differential rt_warnings)
target_compile_definitions(differential_tester PRIVATE
  RT_DIFFERENTIAL_ASSETS="${CMAKE_CURRENT_SOURCE_DIR}/data/differential")
rt_add_test(test_differential SOURCES test_differential.cpp LIBS rt_differential TIMEOUT 600)

# --- the ray tree of one pixel: its recorder in the reference's queue loop (app/reference),
# summed against the reference and, through the differential runner, the GLSL tracer
rt_add_test(test_ray_tree_recorder SOURCES test_ray_tree_recorder.cpp LIBS rt_differential rt_reference TIMEOUT 600)
# its drawing (projection, segments, painter) and its text (table, JSON) (app/raytree)
rt_add_test(test_ray_tree_view SOURCES test_ray_tree_view.cpp LIBS rt_raytree rt_reference rt_scene)
# raytrace --explain and --ray-tree, run as a separate process (app/cli)
rt_add_test(test_ray_tree_cli SOURCES test_ray_tree_cli.cpp)
add_dependencies(test_ray_tree_cli raytrace)
target_compile_definitions(test_ray_tree_cli PRIVATE RT_RAYTRACE_BINARY="$<TARGET_FILE:raytrace>")
# the RayWindow's picked pixel (key Y, a click) under Xvfb: its own display search from 190 up
add_executable(test_ray_tree_window test_ray_tree_window.cpp)
target_link_libraries(test_ray_tree_window PRIVATE rt_test_support rt_warnings rt_window rt_raytree)
add_test(NAME test_ray_tree_window
  COMMAND xvfb-run -a -n 190 -s "-screen 0 1280x720x24" $<TARGET_FILE:test_ray_tree_window>)
set_tests_properties(test_ray_tree_window PROPERTIES TIMEOUT 300
  ENVIRONMENT "QT_QPA_PLATFORM=xcb;RT_TEST_NAME=test_ray_tree_window")
