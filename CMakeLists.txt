cmake_minimum_required(VERSION 3.25)
project(raytrace LANGUAGES CXX VERSION 1.0.0)

# One build layout for every program: the CLI contract says build/bin/.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_AUTOMOC ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(RT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

find_package(Qt5 5.15 REQUIRED COMPONENTS Core Gui Concurrent Test LinguistTools)
find_package(glm CONFIG REQUIRED)
# Wavefront OBJ meshes (app/scene/ObjFile), in double precision: tinyobjloader_double.
find_package(tinyobjloader CONFIG REQUIRED)
# The bounding hierarchy's builder for large scenes (app/hierarchy/EmbreeHierarchy): rtcBuildBVH.
find_package(embree 3 CONFIG REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
# OpenImageIO's CMake config on Debian 12 names a missing include dir; pkg-config is clean.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)

# Warnings are errors, per target (no global flags leak into third-party code), in every
# build, CI's included. Third-party headers (Qt, GLM, OpenImageIO) come from imported
# targets or /usr/include, which the compiler treats as system headers: their warnings
# are theirs, not ours, and need no flag turned off here.
add_library(rt_warnings INTERFACE)
target_compile_options(rt_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror)
if(RT_SANITIZE)
  target_compile_options(rt_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(rt_warnings INTERFACE -fsanitize=address,undefined)
endif()

# Where the programs find bundled data (skyboxes, scenes) when run from the build tree.
set(RT_SOURCE_DATA_DIR ${CMAKE_SOURCE_DIR})

include(GNUInstallDirs)
add_subdirectory(raytrace_shaders)
add_subdirectory(skyboxes)
add_subdirectory(app)
add_subdirectory(bounce_demo)
add_subdirectory(tools)
add_subdirectory(packaging)

enable_testing()
add_subdirectory(tests)
