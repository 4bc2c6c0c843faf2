# sandfall: a falling-sand world. Top-level build: one target per layer.
cmake_minimum_required(VERSION 3.25)
project(sandfall VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(SANDFALL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SANDFALL_FUZZ "Build the libFuzzer targets (clang only; implies the sanitizers)" OFF)

# The step is spread over files by rule family; link-time optimisation lets it inline across them.
# Sanitized builds are for finding faults, not speed: they skip it and build in half the time.
include(CheckIPOSupported)
check_ipo_supported(RESULT SANDFALL_IPO OUTPUT ipo_error LANGUAGES CXX)
if(SANDFALL_IPO AND NOT SANDFALL_SANITIZE AND NOT SANDFALL_FUZZ)
  set(CMAKE_INTERPROCEDURAL_OPTIMIZATION_RELEASE ON)
  set(CMAKE_INTERPROCEDURAL_OPTIMIZATION_RELWITHDEBINFO ON)
endif()

option(SANDFALL_WERROR "Treat compiler warnings as errors" OFF)
option(SANDFALL_TESTS "Build the tests" ON)
option(SANDFALL_BENCH "Build the Google Benchmark timings" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(SANDFALL_WERROR)
  add_compile_options(-Werror)
endif()
if(SANDFALL_FUZZ)
  set(SANDFALL_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(SANDFALL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
  # GCC's instrumentation makes it see uninitialised reads in libstdc++'s <regex> and
  # <functional> that are not there.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()

# The web build (emcmake cmake --preset web): the engine, render, io and the C API as
# WebAssembly, the page in web/, and their tests; none of the desktop's programs.
if(EMSCRIPTEN)
  add_compile_options(-fwasm-exceptions)
  add_link_options(-fwasm-exceptions)
  add_subdirectory(engine)
  add_subdirectory(render)
  add_subdirectory(web)
  add_subdirectory(capi)
  if(SANDFALL_TESTS)
    enable_testing()
    add_subdirectory(tests/web)
  endif()
  return()
endif()

add_subdirectory(engine)
add_subdirectory(render)
add_subdirectory(io)
add_subdirectory(audio)
add_subdirectory(capi)
add_subdirectory(app)
add_subdirectory(bench)
add_subdirectory(cli)
add_subdirectory(tools)
if(SANDFALL_FUZZ)
  add_subdirectory(fuzz)
endif()

if(SANDFALL_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
