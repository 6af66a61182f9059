# Off-screen rendering (OSMesa core profile on llvmpipe; PNG by libpng, text by stb_easy_font
# from libstb-dev).
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
find_path(STB_INCLUDE_DIR stb/stb_easy_font.h REQUIRED)
target_sources(jointsim_sim PRIVATE
  camera.cpp
  colour.cpp
  frame_geometry.cpp
  frame_recorder.cpp
  gl_handles.cpp
  image.cpp
  overlay.cpp
  primitives.cpp
  renderer.cpp
  renderer_setup.cpp
  scene_frame.cpp
  shaders.cpp
)
target_include_directories(jointsim_sim SYSTEM PRIVATE ${STB_INCLUDE_DIR})
target_link_libraries(jointsim_sim PRIVATE PkgConfig::OSMESA PNG::PNG)
