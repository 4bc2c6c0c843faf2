# sandfall_capi: the C API (include/sandfall/sandfall.h) over the engine, render, io and the game; the
# web build links it into WebAssembly, a C program links it as it is.
add_library(sandfall_capi src/sandfall.cpp)
target_include_directories(sandfall_capi PUBLIC include)
target_link_libraries(sandfall_capi PUBLIC sandfall_engine PRIVATE sandfall_render sandfall_io
                      sandfall_game_core)
