# Meshes the project makes itself (no model files to download): the icosphere, the torus
# knot and the rounded cube as indexed triangles, and the OBJ writer. Used by
# tools/mesh_generator (the sample scenes' OBJ files) and raytrace --bench --mesh.
add_library(rt_meshgen STATIC GeneratedMesh.cpp Icosphere.cpp TorusKnot.cpp RoundedCube.cpp ObjWriter.cpp)
target_include_directories(rt_meshgen PUBLIC ${CMAKE_SOURCE_DIR}/app)
target_link_libraries(rt_meshgen PUBLIC glm::glm PRIVATE rt_warnings)
