# sandfall_game_core: the game both front ends play (tools, strokes, undo steps, the keymap),
# without SDL or files; the window links it, and so does the C API for the page.
add_library(sandfall_game_core STATIC src/game.cpp src/keymap.cpp)
target_include_directories(sandfall_game_core PUBLIC include)
target_link_libraries(sandfall_game_core PUBLIC sandfall_engine sandfall_io)
