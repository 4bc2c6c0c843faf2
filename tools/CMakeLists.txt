# Tools that make the project's data: the demo scenes, and the catalogue of experiments.
add_executable(make_scenes make_scenes.cpp)
target_link_libraries(make_scenes PRIVATE sandfall_io)

# The experiments (experiments.h): built in code, shared by their tests and make_experiments.
add_library(sandfall_experiments STATIC experiments.cpp)
target_include_directories(sandfall_experiments PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sandfall_experiments PUBLIC sandfall_io)
target_compile_definitions(sandfall_experiments PRIVATE
  SANDFALL_EXPERIMENTS_DIR="${PROJECT_SOURCE_DIR}/scenes/experiments")
add_executable(make_experiments make_experiments.cpp)
target_link_libraries(make_experiments PRIVATE sandfall_experiments)

# The README's table of keys, from the keymap both front ends read.
add_executable(keys_table keys_table.cpp)
target_link_libraries(keys_table PRIVATE sandfall_game_core)
