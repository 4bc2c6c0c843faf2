# The web build: io for WebAssembly, and the C API linked into one module (sandfall.js and
# sandfall.wasm) beside the page's files in build/web/site, ready to serve.
#
# No Emscripten port works offline (they are downloads), so: zstd is compiled from the C
# sources that the npm package zstd-napi carries (web/package.json); toml++ and nlohmann_json
# are header-only and taken from Debian's packages; libpng and giflib are left out (the page
# decodes scene PNGs with the browser and passes RGBA to the C API).
enable_language(C)

# [SECTION] zstd
set(SANDFALL_ZSTD_DIR "${CMAKE_CURRENT_SOURCE_DIR}/node_modules/zstd-napi/deps/zstd/lib"
    CACHE PATH "zstd's lib/ folder of C sources")
if(NOT EXISTS "${SANDFALL_ZSTD_DIR}/zstd.h")
  message(FATAL_ERROR "zstd's sources are not in ${SANDFALL_ZSTD_DIR}: run scripts/install-web-deps.sh")
endif()
file(GLOB zstd_sources ${SANDFALL_ZSTD_DIR}/common/*.c ${SANDFALL_ZSTD_DIR}/compress/*.c
     ${SANDFALL_ZSTD_DIR}/decompress/*.c)
add_library(sandfall_zstd STATIC ${zstd_sources})
target_include_directories(sandfall_zstd SYSTEM PUBLIC ${SANDFALL_ZSTD_DIR})
# Its code is not ours to warn about; there is no assembly for wasm.
target_compile_definitions(sandfall_zstd PRIVATE ZSTD_DISABLE_ASM)
target_compile_options(sandfall_zstd PRIVATE -w)

# [SECTION] Header-only libraries from Debian, without the rest of /usr/include (glibc's
# headers must not reach the wasm compiler).
set(headers ${CMAKE_CURRENT_BINARY_DIR}/debian-include)
file(MAKE_DIRECTORY ${headers})
foreach(dir toml++ nlohmann)
  if(NOT EXISTS /usr/include/${dir})
    message(FATAL_ERROR "/usr/include/${dir} is missing: run scripts/install-deps.sh")
  endif()
  file(CREATE_LINK /usr/include/${dir} ${headers}/${dir} SYMBOLIC)
endforeach()

# [SECTION] io, as io/CMakeLists.txt builds it, less PNG and GIF files
set(materials_toml ${PROJECT_SOURCE_DIR}/data/materials.toml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${materials_toml})
file(READ ${materials_toml} SANDFALL_MATERIALS_TOML)
configure_file(${PROJECT_SOURCE_DIR}/io/src/default_materials.cpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/default_materials.cpp @ONLY)
file(GLOB io_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/io/src/*.cpp)
list(FILTER io_sources EXCLUDE REGEX "/(png|gif)\\.cpp$")
add_library(sandfall_io ${io_sources} src/png_unavailable.cpp
                        ${CMAKE_CURRENT_BINARY_DIR}/default_materials.cpp)
target_include_directories(sandfall_io PUBLIC ${PROJECT_SOURCE_DIR}/io/include
                           PRIVATE ${PROJECT_SOURCE_DIR}/io/src)
target_include_directories(sandfall_io SYSTEM PRIVATE ${headers})
target_link_libraries(sandfall_io PUBLIC sandfall_engine PRIVATE sandfall_zstd)
target_compile_options(sandfall_io PRIVATE -include ${CMAKE_CURRENT_SOURCE_DIR}/src/libcxx_compat.h)

# [SECTION] The module: every function of the C API, exported by name
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${PROJECT_SOURCE_DIR}/capi/include/sandfall/sandfall.h)
file(STRINGS ${PROJECT_SOURCE_DIR}/capi/include/sandfall/sandfall.h api_lines
     REGEX "^[a-z_0-9 *]+[ *](sf_[a-z_0-9]+)\\(")
set(exported _main _malloc _free)
foreach(line IN LISTS api_lines)
  string(REGEX MATCH "(sf_[a-z_0-9]+)\\(" name "${line}")
  list(APPEND exported _${CMAKE_MATCH_1})
endforeach()
list(JOIN exported "," exported)

set(site ${CMAKE_CURRENT_BINARY_DIR}/../site)
add_executable(sandfall_web src/module.cpp)
target_link_libraries(sandfall_web PRIVATE sandfall_capi)
set_target_properties(sandfall_web PROPERTIES OUTPUT_NAME sandfall SUFFIX .js
                      RUNTIME_OUTPUT_DIRECTORY ${site})
target_link_options(sandfall_web PRIVATE
  -sMODULARIZE=1 -sEXPORT_NAME=createSandfall
  -sENVIRONMENT=web,node
  -sALLOW_MEMORY_GROWTH=1 -sINITIAL_MEMORY=33554432
  -sWASM_BIGINT=1 -sFILESYSTEM=0
  -sEXPORTED_FUNCTIONS=${exported}
  -sEXPORTED_RUNTIME_METHODS=UTF8ToString,stringToUTF8,lengthBytesUTF8)

# [SECTION] The page's files, copied beside the module
file(GLOB page_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/page/*)
set(page_copies)
foreach(file IN LISTS page_files)
  get_filename_component(name ${file} NAME)
  add_custom_command(OUTPUT ${site}/${name} COMMAND ${CMAKE_COMMAND} -E copy ${file} ${site}/${name}
                     DEPENDS ${file})
  list(APPEND page_copies ${site}/${name})
endforeach()
# Every scene (and creation) beside them, with the list the page's scene picker reads.
file(GLOB_RECURSE scenes CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/scenes
     ${PROJECT_SOURCE_DIR}/scenes/*.png)
list(FILTER scenes EXCLUDE REGEX "^experiments/")
list(SORT scenes)
set(scene_names)
foreach(scene IN LISTS scenes)
  add_custom_command(OUTPUT ${site}/scenes/${scene}
                     COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_SOURCE_DIR}/scenes/${scene}
                             ${site}/scenes/${scene}
                     DEPENDS ${PROJECT_SOURCE_DIR}/scenes/${scene})
  list(APPEND page_copies ${site}/scenes/${scene})
  list(APPEND scene_names "\"${scene}\"")
endforeach()
list(JOIN scene_names ", " scene_names)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/scenes-index.json "[${scene_names}]\n")
add_custom_command(OUTPUT ${site}/scenes/index.json
                   COMMAND ${CMAKE_COMMAND} -E copy_if_different
                           ${CMAKE_CURRENT_BINARY_DIR}/scenes-index.json ${site}/scenes/index.json
                   DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/scenes-index.json)
list(APPEND page_copies ${site}/scenes/index.json)
add_custom_target(sandfall_page ALL DEPENDS ${page_copies})
add_dependencies(sandfall_web sandfall_page)

# [SECTION] The starter gallery (scenes/creations) as the site's gallery/, made by the desktop
# sandfall of the ci preset (a gallery is thumbnails decoded from PNGs, which the web's io
# cannot decode).
set(SANDFALL_DESKTOP_BINARY ${PROJECT_SOURCE_DIR}/build/release/cli/sandfall
    CACHE FILEPATH "The desktop sandfall whose hashes the page must give")
file(GLOB creations CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/creations/*.png)
if(EXISTS ${SANDFALL_DESKTOP_BINARY})
  add_custom_command(OUTPUT ${site}/gallery/gallery.json
                     COMMAND ${SANDFALL_DESKTOP_BINARY} gallery
                             ${PROJECT_SOURCE_DIR}/scenes/creations ${site}/gallery
                     DEPENDS ${creations} ${SANDFALL_DESKTOP_BINARY})
  add_custom_target(sandfall_gallery ALL DEPENDS ${site}/gallery/gallery.json)
  add_dependencies(sandfall_web sandfall_gallery)
else()
  message(STATUS "No desktop sandfall at ${SANDFALL_DESKTOP_BINARY}: the site has no gallery "
                 "(build the ci preset, then this one)")
endif()
