# fae_render: pictures of meshes (docs/rendering.md). Kept out of fae_framework so that only
# programs that draw link OpenGL (through EGL), libpng and stb_image.
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(PNG REQUIRED)
find_path(STB_INCLUDE_DIR stb/stb_image.h REQUIRED)
find_library(STB_LIBRARY stb REQUIRED)

add_library(fae_render SHARED
  bitmap_font.cpp
  camera.cpp
  contact_sheet.cpp
  gl_context.cpp
  image_io.cpp
  overlay.cpp
  palette.cpp
  render_input.cpp
  renderer.cpp
)
add_library(fae::render ALIAS fae_render)
target_link_libraries(fae_render PUBLIC fae::framework PRIVATE OpenGL::OpenGL OpenGL::EGL PNG::PNG ${STB_LIBRARY} fmt::fmt ${CMAKE_DL_LIBS})
target_include_directories(fae_render PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${STB_INCLUDE_DIR})
set_target_properties(fae_render PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

if(FAE_BUILD_TESTS)
  add_subdirectory(tests)
endif()
