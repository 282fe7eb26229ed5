# The bundled skyboxes (lake/, sunset/, orientation/) and the sample-scene textures
# (scenes/textures/) are generated, not drawn: generator/ computes every texel from its
# direction by the scene format's cube-map rule. See README.md.
#
# rt_skygen is the generator's core, a library so the tests can regenerate and check it.
add_library(rt_skygen STATIC
  generator/BlockGlyphs.cpp
  generator/Catalogue.cpp
  generator/CubeFace.cpp
  generator/LakeSky.cpp
  generator/Noise.cpp
  generator/OrientationPattern.cpp
  generator/Render.cpp
  generator/SunsetSky.cpp
  generator/Terrain.cpp
  generator/Textures.cpp
  generator/Water.cpp)
target_include_directories(rt_skygen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rt_skygen PUBLIC rt_image glm::glm PRIVATE Threads::Threads rt_warnings)

add_executable(generate_skyboxes generator/main.cpp)
target_link_libraries(generate_skyboxes PRIVATE rt_skygen rt_warnings)
