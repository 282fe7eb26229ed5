# frame_strip: frames side by side (the README's strip of the bouncing ball); a tool of
# the project's docs, not installed.
add_executable(frame_strip main.cpp)
target_link_libraries(frame_strip PRIVATE rt_image rt_scene rt_warnings)
