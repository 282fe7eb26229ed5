add_library(rt_hierarchy STATIC Bounds.cpp BoundingHierarchy.cpp EmbreeHierarchy.cpp SceneHierarchy.cpp)
target_include_directories(rt_hierarchy PUBLIC ${CMAKE_SOURCE_DIR}/app)
target_link_libraries(rt_hierarchy PUBLIC rt_scene glm::glm PRIVATE embree rt_warnings)
