# Benchmarks: the standard scenes (shared with `sandfall bench`) and Google Benchmark timings.
add_library(sandfall_benchlib STATIC scenes.cpp)
target_include_directories(sandfall_benchlib PUBLIC .)
target_link_libraries(sandfall_benchlib PUBLIC sandfall_engine)

if(SANDFALL_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(sandfall_bench benchmarks.cpp)
  target_link_libraries(sandfall_bench PRIVATE sandfall_benchlib sandfall_render sandfall_io
                        benchmark::benchmark)
  target_compile_definitions(sandfall_bench PRIVATE SANDFALL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
