# What the operating system provides beyond standard C++ and Qt: isolated work (a child
# process with bounded memory and time) and facts about the system (IsolatedCall.h,
# SystemFacts.h). A port implements those two headers in a folder of its own here; the
# rest of the tree calls no system interface (docs/portability.md).
#   posix/     fork, setrlimit, poll, waitpid; Linux's /proc (the default where UNIX is set)
#   fallback/  the work in this process, facts unknown (the default elsewhere)
# -DRT_PLATFORM=fallback builds the fallback on a POSIX system too.
if(UNIX)
  set(rt_default_platform posix)
else()
  set(rt_default_platform fallback)
endif()
set(RT_PLATFORM ${rt_default_platform} CACHE STRING "system interface implementation: posix or fallback")
set_property(CACHE RT_PLATFORM PROPERTY STRINGS posix fallback)
if(RT_PLATFORM STREQUAL "posix")
  set(rt_platform_sources posix/ChildProcessCall.cpp posix/SystemFactsPosix.cpp)
elseif(RT_PLATFORM STREQUAL "fallback")
  set(rt_platform_sources fallback/IsolatedCallFallback.cpp fallback/SystemFactsFallback.cpp)
else()
  message(FATAL_ERROR "RT_PLATFORM must be posix or fallback, not ${RT_PLATFORM}")
endif()

add_library(rt_platform STATIC InProcessCall.cpp ${rt_platform_sources})
target_include_directories(rt_platform PUBLIC ${CMAKE_SOURCE_DIR}/app)
target_link_libraries(rt_platform PRIVATE rt_warnings)
