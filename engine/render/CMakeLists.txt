# Pictures (PNG/SVG through cairo) and VTK files of pile snapshots.
# fontconfig only for release_font_caches(); cairo itself is found by the top level.
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig)

add_library(sandpile_render STATIC
  colour.cpp
  font_caches.cpp
  picture_decorations.cpp
  picture_layout.cpp
  particle_dump.cpp
  pile_picture.cpp
  snapshot_check.cpp
  text_file.cpp
  vtk_reader.cpp
  vtk_writer.cpp)
# Headers are included as "engine/render/..." and "engine/state/...", from the repo root.
target_include_directories(sandpile_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)
target_link_libraries(sandpile_render
  PUBLIC PkgConfig::CAIRO fmt::fmt
  PRIVATE PkgConfig::FONTCONFIG sandpile_warnings)
target_compile_features(sandpile_render PUBLIC cxx_std_20)
