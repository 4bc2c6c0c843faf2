# Tools that make the project's data: the demo scenes.
add_executable(make_scenes make_scenes.cpp)
target_link_libraries(make_scenes PRIVATE sandfall_io)
