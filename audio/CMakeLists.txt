# sandfall_audio: the game's sound effects, synthesised from what happens on screen. Plain
# C++: no engine, no SDL (the window hands the samples to SDL's audio output).
add_library(sandfall_audio src/synth.cpp)
target_include_directories(sandfall_audio PUBLIC include)
