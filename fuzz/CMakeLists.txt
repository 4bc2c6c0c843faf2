# libFuzzer targets for everything sandfall reads from a file, and for the C API driven by a
# stream of calls. Built only in the fuzz build (scripts/fuzz.sh): clang, with AddressSanitizer
# and UndefinedBehaviorSanitizer.
foreach(target scene_png sand creation link materials replay capi)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE sandfall_io)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_capi PRIVATE sandfall_capi)
