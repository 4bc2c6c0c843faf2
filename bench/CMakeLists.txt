# Benchmarks: the standard scenes (shared with `sandfall bench`) and Google Benchmark timings.
set(demo_png ${PROJECT_SOURCE_DIR}/scenes/demo.png)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${demo_png})
file(READ ${demo_png} demo_hex HEX)
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," SANDFALL_DEMO_PNG_BYTES "${demo_hex}")
configure_file(demo_scene.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/demo_scene.cpp @ONLY)

add_library(sandfall_benchlib STATIC scenes.cpp ${CMAKE_CURRENT_BINARY_DIR}/demo_scene.cpp)
target_include_directories(sandfall_benchlib PUBLIC .)
target_link_libraries(sandfall_benchlib PUBLIC sandfall_engine PRIVATE sandfall_io)

if(SANDFALL_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(sandfall_bench benchmarks.cpp)
  target_link_libraries(sandfall_bench PRIVATE sandfall_benchlib sandfall_render sandfall_io
                        benchmark::benchmark)
endif()
