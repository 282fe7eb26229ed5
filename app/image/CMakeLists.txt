add_library(rt_image STATIC
  ImageFile.cpp ImageHeader.cpp PngText.cpp MetadataStripping.cpp ImageBudget.cpp ImageDecoder.cpp IsolatedDecode.cpp ImageCompare.cpp FrameStrip.cpp)
target_include_directories(rt_image PUBLIC ${CMAKE_SOURCE_DIR}/app)
target_link_libraries(rt_image PUBLIC glm::glm rt_platform PRIVATE PkgConfig::OIIO rt_warnings)
