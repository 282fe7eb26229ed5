# libFuzzer targets for the loaders: the scene loader, the image/skybox loading path and the
# meshes' OBJ files fed arbitrary bytes, under AddressSanitizer and UndefinedBehaviorSanitizer. A project of its
# own, because libFuzzer needs clang (the project builds with g++); tests/fuzz/run.sh builds
# and runs it (CI: .ci/run). The loaders' own sources are compiled here, instrumented.
#   cmake -S tests/fuzz -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++
cmake_minimum_required(VERSION 3.25)
project(raytrace_fuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz targets need clang++ (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()

find_package(Qt5 5.15 REQUIRED COMPONENTS Core)
find_package(glm CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)

set(RT_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../..)
set(RT_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

# tinyobjloader from its header, instrumented like the loaders (its warnings are its own).
add_library(rt_fuzz_tinyobjloader STATIC TinyObjLoader.cpp)
target_compile_definitions(rt_fuzz_tinyobjloader PUBLIC TINYOBJLOADER_USE_DOUBLE)
target_compile_options(rt_fuzz_tinyobjloader PRIVATE -fsanitize=fuzzer-no-link ${RT_SANITIZERS})

# The system interface's child process (app/platform/posix), under the sanitizers but
# without coverage counters: its loops count how the kernel hands over the pipe's bytes
# and how often poll waits, which depend on the machine's load and not on the input, and
# as coverage they made two runs of one seed take different inputs into the corpus.
add_library(rt_fuzz_platform STATIC
  ${RT_ROOT}/app/platform/InProcessCall.cpp
  ${RT_ROOT}/app/platform/posix/ChildProcessCall.cpp
  ${RT_ROOT}/app/platform/posix/SystemFactsPosix.cpp
)
target_include_directories(rt_fuzz_platform PUBLIC ${RT_ROOT}/app)
target_compile_options(rt_fuzz_platform PRIVATE -Wall -Wextra -Wpedantic -Werror ${RT_SANITIZERS})

add_library(rt_fuzz_loaders STATIC
  ${RT_ROOT}/app/scene/Scene.cpp
  ${RT_ROOT}/app/scene/SceneLoader.cpp
  ${RT_ROOT}/app/scene/ObjFile.cpp
  ${RT_ROOT}/app/scene/MeshCache.cpp
  ${RT_ROOT}/app/scene/TriangleList.cpp
  ${RT_ROOT}/app/image/ImageFile.cpp
  ${RT_ROOT}/app/image/ImageHeader.cpp
  ${RT_ROOT}/app/image/MetadataStripping.cpp
  ${RT_ROOT}/app/image/ImageBudget.cpp
  ${RT_ROOT}/app/image/ImageDecoder.cpp
  ${RT_ROOT}/app/image/IsolatedDecode.cpp
  ${RT_ROOT}/app/skybox/SkyboxLoader.cpp
  ${RT_ROOT}/app/program/DataDirectory.cpp
  FuzzInputs.cpp
)
target_include_directories(rt_fuzz_loaders PUBLIC ${RT_ROOT}/app ${CMAKE_CURRENT_SOURCE_DIR})
# FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION, libFuzzer's convention for code that must
# behave the same on every run of an input: the image budget does not age (ImageBudget.cpp).
target_compile_definitions(rt_fuzz_loaders PRIVATE RT_SOURCE_DATA_DIR="${RT_ROOT}"
  PUBLIC FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION)
target_link_libraries(rt_fuzz_loaders PUBLIC Qt5::Core glm::glm PkgConfig::OIIO rt_fuzz_tinyobjloader rt_fuzz_platform)
target_compile_options(rt_fuzz_loaders PUBLIC -Wall -Wextra -Wpedantic -Werror -Wno-deprecated-copy
  -fsanitize=fuzzer-no-link ${RT_SANITIZERS})

foreach(target fuzz_scene_loader fuzz_image_loading fuzz_obj_file)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE rt_fuzz_loaders)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer ${RT_SANITIZERS})
endforeach()
target_compile_definitions(fuzz_scene_loader PRIVATE
  RT_FUZZ_SCENE_BASE_DIR="${RT_ROOT}/tests/data/scene_loader")
