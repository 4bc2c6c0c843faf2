# sandfall: the command-line program.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
add_executable(sandfall main.cpp common.cpp run.cpp materials.cpp bench.cpp play.cpp gallery.cpp)
target_link_libraries(sandfall PRIVATE sandfall_engine sandfall_render sandfall_io sandfall_benchlib sandfall_app CLI11::CLI11
                      nlohmann_json::nlohmann_json)
target_compile_definitions(sandfall PRIVATE SANDFALL_VERSION="${PROJECT_VERSION}")
