# CPU reference tracer in double precision: the expected image of the render tests.
add_library(rt_reference STATIC
  BilinearFilter.cpp
  CameraRays.cpp
  LightSampling.cpp
  LocalTerm.cpp
  Optics.cpp
  PixelTracer.cpp
  PlaneIntersection.cpp
  RayOffset.cpp
  RayTree.cpp
  RayTreeRecorder.cpp
  ReferenceTracer.cpp
  SceneIntersector.cpp
  SkyboxLookup.cpp
  SphereIntersection.cpp
  TextureLookup.cpp
  TriangleHierarchy.cpp
  TriangleIntersection.cpp
  TriangleSurface.cpp
)
target_link_libraries(rt_reference PUBLIC rt_scene PUBLIC rt_hierarchy PRIVATE rt_warnings Threads::Threads)
