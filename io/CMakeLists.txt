# sandfall_io: materials files, scene PNGs, PNG writing, atomic file writes.
find_package(PNG REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)

set(materials_toml ${PROJECT_SOURCE_DIR}/data/materials.toml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${materials_toml})
file(READ ${materials_toml} SANDFALL_MATERIALS_TOML)
configure_file(src/default_materials.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/default_materials.cpp @ONLY)

add_library(sandfall_io
  src/materials_file.cpp
  src/files.cpp
  src/messages.cpp
  src/png.cpp
  src/scene.cpp
  src/history.cpp
  src/replay.cpp
  src/replay_events.cpp
  src/stats.cpp
  src/gif.cpp
  src/save.cpp
  src/creation.cpp
  src/link.cpp
  src/packing.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/default_materials.cpp
)
target_include_directories(sandfall_io PUBLIC include PRIVATE src)
# Fuzzing compiles toml++ header-only, so that the parser is instrumented too.
if(SANDFALL_FUZZ)
  set(toml_lib)
else()
  set(toml_lib tomlplusplus::tomlplusplus)
endif()
target_link_libraries(sandfall_io PUBLIC sandfall_engine PRIVATE PNG::PNG ${toml_lib}
                      PkgConfig::ZSTD nlohmann_json::nlohmann_json gif)
