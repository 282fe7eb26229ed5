# Facts about the installed program: where its bundled data is, and its version.
# The git revision is read when the build is configured (cmake re-reads it on a re-run).
find_package(Git QUIET)
set(RT_GIT_REVISION "")
if(GIT_FOUND AND EXISTS ${CMAKE_SOURCE_DIR}/.git)
  execute_process(COMMAND ${GIT_EXECUTABLE} -C ${CMAKE_SOURCE_DIR} describe --always --dirty --abbrev=8
    OUTPUT_VARIABLE RT_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
endif()

add_library(rt_program STATIC DataDirectory.cpp Version.cpp)
target_include_directories(rt_program PUBLIC ${CMAKE_SOURCE_DIR}/app)
target_link_libraries(rt_program PRIVATE rt_platform rt_warnings)
target_compile_definitions(rt_program PRIVATE
  RT_SOURCE_DATA_DIR="${RT_SOURCE_DATA_DIR}" RT_VERSION="${PROJECT_VERSION}" RT_GIT_REVISION="${RT_GIT_REVISION}")
