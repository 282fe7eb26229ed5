# Installing and packaging (README "Install and package"):
#   cmake --install build --prefix /usr/local     programs, data, menu entries, icons
#   (cd build && cpack -G DEB)                    build/raytrace_<version>_amd64.deb
# Installed layout (GNUInstallDirs): bin/raytrace, bin/bounce_demo; share/raytrace/
# skyboxes and scenes (found by the programs beside their prefix: app/program/
# DataDirectory.h); share/applications/*.desktop; share/icons/hicolor/256x256/apps/*.png
# (rendered by the programs themselves: `raytrace --render scenes/glass_ball.json -o
# packaging/icons/raytrace.png --size 256x256`, `bounce_demo --render
# packaging/icons/bounce_demo.png --size 256x256 --time 0.4 --material 2`).
include(GNUInstallDirs)

set(RT_INSTALL_DATA_DIR ${CMAKE_INSTALL_DATADIR}/raytrace)
# The bundled skyboxes' faces only (not the generator that made them).
foreach(skybox lake sunset orientation)
  install(DIRECTORY ${CMAKE_SOURCE_DIR}/skyboxes/${skybox} DESTINATION ${RT_INSTALL_DATA_DIR}/skyboxes)
endforeach()
install(DIRECTORY ${CMAKE_SOURCE_DIR}/scenes/ DESTINATION ${RT_INSTALL_DATA_DIR}/scenes)
install(FILES raytrace.desktop bounce_demo.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES icons/raytrace.png icons/bounce_demo.png DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/256x256/apps)

set(CPACK_PACKAGE_NAME raytrace)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Real-time GLSL ray tracer and OpenGL bouncing-ball demo for a graphics course")
set(CPACK_PACKAGE_CONTACT "raytrace maintainers <raytrace@example.org>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
# The build is RelWithDebInfo: the package ships the programs stripped.
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
# Depends from the shared libraries actually linked (dpkg-shlibdeps), plus Mesa's drivers,
# which libEGL and libOSMesa load at run time (llvmpipe where there is no GPU driver).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libegl-mesa0, libgl1-mesa-dri")
include(CPack)
