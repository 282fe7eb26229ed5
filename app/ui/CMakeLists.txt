# What both windows (the RayWindow and bounce_demo's) show over their GL frame: the key
# table that also writes the F1 help, the overlay's text layout, and the UI language.
add_library(rt_ui STATIC KeyBindings.cpp OverlayPainter.cpp)
target_include_directories(rt_ui PUBLIC ${CMAKE_SOURCE_DIR}/app)
target_link_libraries(rt_ui PUBLIC Qt5::Gui PRIVATE rt_warnings)
