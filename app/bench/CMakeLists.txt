# raytrace --bench: accuracy knobs against time per frame (plan, runner, report, plot), and
# the scaling sweep against the number of spheres (generated scenes, POV-Ray export and run),
# and the glass mesh beside POV-Ray (generated OBJ, loaded end to end).
add_library(rt_bench STATIC BenchPlan.cpp BenchRunner.cpp BenchReport.cpp BenchPlot.cpp BenchCommand.cpp
  ScalingScene.cpp ScalingSweep.cpp InterleavedTiming.cpp MeshBench.cpp MeshLoadBench.cpp PovRayExport.cpp PovRayRun.cpp)
target_include_directories(rt_bench PUBLIC ${CMAKE_SOURCE_DIR}/app)
target_link_libraries(rt_bench
  PUBLIC rt_cli rt_gl rt_context rt_reference rt_scene rt_meshgen rt_image Qt5::Gui
  PRIVATE rt_platform rt_warnings)
