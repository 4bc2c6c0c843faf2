# sandfall_app: the game window. SDL2 and Dear ImGui (Debian's libimgui-dev, with its SDL and
# SDL_Renderer backends compiled from the sources Debian ships) are used here and nowhere else.
find_package(SDL2 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

set(imgui_backends /usr/share/doc/libimgui-dev/examples/backends)
find_path(IMGUI_BACKENDS_INCLUDE imgui_impl_sdl.h PATH_SUFFIXES imgui/backends REQUIRED)
find_path(IMGUI_INCLUDE imgui.h PATH_SUFFIXES imgui REQUIRED)
add_library(sandfall_imgui_backends STATIC
  ${imgui_backends}/imgui_impl_sdl.cpp
  ${imgui_backends}/imgui_impl_sdlrenderer.cpp)
target_include_directories(sandfall_imgui_backends PUBLIC ${IMGUI_INCLUDE} ${IMGUI_BACKENDS_INCLUDE})
target_link_libraries(sandfall_imgui_backends PUBLIC PkgConfig::IMGUI SDL2::SDL2)
target_compile_options(sandfall_imgui_backends PRIVATE -w)  # not our code

# The window's game without SDL: the shared game (game/) with its files, the view, the settings,
# the sound's listener, the clips (tested on their own in tests/app); the window on top of it.
add_library(sandfall_game STATIC src/game.cpp src/view.cpp src/settings.cpp src/files.cpp
                                 src/listen.cpp src/clip.cpp)
target_include_directories(sandfall_game PUBLIC include src)
target_link_libraries(sandfall_game PUBLIC sandfall_game_core sandfall_engine sandfall_io
                      sandfall_audio PRIVATE sandfall_render)

add_library(sandfall_app STATIC src/app.cpp src/panels.cpp src/sound.cpp)
target_include_directories(sandfall_app PUBLIC include PRIVATE src)
target_link_libraries(sandfall_app PUBLIC sandfall_engine PRIVATE sandfall_game sandfall_render
                      sandfall_io sandfall_imgui_backends)
# The open dialog lists sandfall's own scenes after the folder's worlds.
target_compile_definitions(sandfall_app PRIVATE SANDFALL_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
