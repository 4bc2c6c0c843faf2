# sandfall_render: world -> RGBA pixels. No SDL, no files.
add_library(sandfall_render src/render.cpp)
target_include_directories(sandfall_render PUBLIC include)
target_link_libraries(sandfall_render PUBLIC sandfall_engine)
