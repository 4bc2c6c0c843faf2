# Tests, mirroring the source tree. Each test states a behaviour in its name.
find_package(GTest REQUIRED)
include(GoogleTest)

add_library(sandfall_test_support STATIC support/grid.cpp)
target_include_directories(sandfall_test_support PUBLIC support)
target_link_libraries(sandfall_test_support PUBLIC sandfall_engine sandfall_io GTest::gtest)

function(sandfall_test name)
  if(NOT ARGN)
    return()
  endif()
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE sandfall_test_support sandfall_render GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SANDFALL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SANDFALL_BINARY="$<TARGET_FILE:sandfall>"
    # The long runs take fewer steps under the sanitizers (each says why).
    $<$<BOOL:${SANDFALL_SANITIZE}>:SANDFALL_SANITIZED>)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

file(GLOB engine_tests CONFIGURE_DEPENDS engine/*_test.cpp)
sandfall_test(engine_tests ${engine_tests})
if(TARGET engine_tests)
  # The engine's units that have no public face of their own (the air field) are tested directly.
  target_include_directories(engine_tests PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
endif()
file(GLOB io_tests CONFIGURE_DEPENDS io/*_test.cpp)
sandfall_test(io_tests ${io_tests})
if(TARGET io_tests)
  # To read back the GIFs written, and to make saves whose payload is crafted.
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
  target_link_libraries(io_tests PRIVATE gif PkgConfig::ZSTD)
  # The replay format's table of events, whose forms are tested one by one.
  target_include_directories(io_tests PRIVATE ${PROJECT_SOURCE_DIR}/io/src)
endif()
file(GLOB render_tests CONFIGURE_DEPENDS render/*_test.cpp)
sandfall_test(render_tests ${render_tests})
file(GLOB audio_tests CONFIGURE_DEPENDS audio/*_test.cpp)
sandfall_test(audio_tests ${audio_tests})
if(TARGET audio_tests)
  target_link_libraries(audio_tests PRIVATE sandfall_audio)
endif()
# The game's logic without its window (app/src, no SDL).
file(GLOB app_tests CONFIGURE_DEPENDS app/*_test.cpp)
sandfall_test(app_tests ${app_tests})
if(TARGET app_tests)
  target_link_libraries(app_tests PRIVATE sandfall_game gif)  # gif: to read back the clips
endif()
file(GLOB capi_tests CONFIGURE_DEPENDS capi/*_test.cpp)
sandfall_test(capi_tests ${capi_tests})
if(TARGET capi_tests)
  target_link_libraries(capi_tests PRIVATE sandfall_capi)
  # The header from C, as the README's example uses it.
  enable_language(C)
  add_executable(capi_from_c capi/from_c.c)
  target_link_libraries(capi_from_c PRIVATE sandfall_capi)
  set_target_properties(capi_from_c PROPERTIES LINKER_LANGUAGE CXX C_STANDARD 99)
  add_test(NAME CApi.FromCAStrokeOfSandLandsOnTheFloor COMMAND capi_from_c)
endif()
# The catalogue of experiments (tools/experiments.h), each judged as a player sees it.
file(GLOB experiments_tests CONFIGURE_DEPENDS experiments/*_test.cpp)
sandfall_test(experiments_tests ${experiments_tests})
if(TARGET experiments_tests)
  target_link_libraries(experiments_tests PRIVATE sandfall_experiments)
endif()
file(GLOB cli_tests CONFIGURE_DEPENDS cli/*_test.cpp)
sandfall_test(cli_tests ${cli_tests})
if(TARGET cli_tests)
  add_dependencies(cli_tests sandfall)
  find_package(nlohmann_json REQUIRED)
  target_link_libraries(cli_tests PRIVATE nlohmann_json::nlohmann_json)
endif()

# End to end: the real window under Xvfb, driven by xdotool.
add_executable(shotcheck app/shotcheck.cpp)
target_link_libraries(shotcheck PRIVATE sandfall_io gif)
# Each script starts its own X server (Xvfb -displayfd: a free display, named once it accepts
# connections), its own settings folder and SDL's dummy or disk audio driver.
find_program(XVFB Xvfb)
find_program(XDOTOOL xdotool)
find_program(IMPORT import)
find_program(XWININFO xwininfo)
if(XVFB AND XDOTOOL AND IMPORT AND XWININFO)
  function(sandfall_e2e name script)
    add_test(NAME ${name} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/${script}
             $<TARGET_FILE:sandfall> $<TARGET_FILE:shotcheck> ${ARGN})
    set_tests_properties(${name} PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE
      # Under the asan preset: the system's D-Bus library, loaded by SDL, keeps memory until
      # exit that LeakSanitizer cannot attribute; the headless tests check sandfall's own leaks.
      ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
  endfunction()
  sandfall_e2e(App.EndToEndStrokeFallsSavesAndReplays e2e.sh)
  sandfall_e2e(App.HeatViewAndReloadingTheMaterials e2e_heat.sh ${PROJECT_SOURCE_DIR})
  sandfall_e2e(App.TheBrushIsSeenAndTheToolsAndMaterialsAreAtHand e2e_brush.sh)
  sandfall_e2e(App.TheWorldFitsTheWindowAndTheLayoutAnySize e2e_view.sh)
  sandfall_e2e(App.TheHudTellsTheTruth e2e_hud.sh)
  sandfall_e2e(App.OpenListsTheFolderAndSettingsAreKept e2e_files.sh)
  sandfall_e2e(App.SoundFollowsTheFireAndMutes e2e_sound.sh)
  sandfall_e2e(App.AirAndElectricViewsTheWindAndTheSparkBrush e2e_air.sh ${PROJECT_SOURCE_DIR})
  sandfall_e2e(App.TheBodyBrushDropsOneLoosePieceThatFalls e2e_bodies.sh)
  sandfall_e2e(App.AClickOnThePanelsLeavesTheNextDragToTheWorld e2e_panels.sh)
else()
  message(WARNING "Xvfb, xdotool, xwininfo (x11-utils) or import (imagemagick) missing: the end-to-end tests of the window are left out")
endif()
