# What both windows (the RayWindow and bounce_demo's) show over their GL frame: the key
# table that also writes the F1 help, the overlay's text layout, and the UI language.
#
# Translations: app/translations/*.ts (in the tree, edited with Qt Linguist or by hand)
# are compiled by lrelease into .qm files and built in as the resource :/translations/.
# `cmake --build build --target update_translations` runs lupdate over the sources to
# add new strings to the .ts files (tests/test_translations checks none is missing).
set(RT_TRANSLATION_SOURCES ${CMAKE_SOURCE_DIR}/app/translations/raytrace_zh_CN.ts)
set_source_files_properties(${RT_TRANSLATION_SOURCES} PROPERTIES OUTPUT_LOCATION ${CMAKE_CURRENT_BINARY_DIR})
qt5_add_translation(RT_TRANSLATION_QM ${RT_TRANSLATION_SOURCES})
set(qrc "<RCC>\n  <qresource prefix=\"/translations\">\n")
foreach(qm IN LISTS RT_TRANSLATION_QM)
  get_filename_component(name ${qm} NAME)
  string(APPEND qrc "    <file alias=\"${name}\">${qm}</file>\n")
endforeach()
string(APPEND qrc "  </qresource>\n</RCC>\n")
# Written at configure time (only when it changes), so that qt5_add_resources reads it and
# makes the resource depend on the .qm files lrelease builds.
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/translations.qrc CONTENT "${qrc}" @ONLY)
qt5_add_resources(RT_TRANSLATION_RCC ${CMAKE_CURRENT_BINARY_DIR}/translations.qrc)

add_library(rt_ui STATIC KeyBindings.cpp OverlayPainter.cpp FrameRateMeter.cpp Translations.cpp ${RT_TRANSLATION_RCC})
target_include_directories(rt_ui PUBLIC ${CMAKE_SOURCE_DIR}/app)
target_link_libraries(rt_ui PUBLIC Qt5::Gui PRIVATE rt_warnings)

# The folders whose strings are the UI: the windows, their shared parts, bounce_demo.
set(RT_TRANSLATED_DIRS ${CMAKE_SOURCE_DIR}/app/ui ${CMAKE_SOURCE_DIR}/app/window ${CMAKE_SOURCE_DIR}/bounce_demo)
set(RT_TRANSLATED_DIRS ${RT_TRANSLATED_DIRS} CACHE INTERNAL "folders lupdate reads (tests/test_translations)")
add_custom_target(update_translations
  COMMAND Qt5::lupdate -I ${CMAKE_SOURCE_DIR}/app -locations none ${RT_TRANSLATED_DIRS} -no-obsolete -ts ${RT_TRANSLATION_SOURCES}
  COMMENT "lupdate: new UI strings into app/translations/*.ts" VERBATIM)
