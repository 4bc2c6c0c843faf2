# The web build's tests: the C API's tests (tests/capi) built for WebAssembly and run under
# node, the module against the desktop program, and the page in Debian's chromium.
find_program(NODE node REQUIRED)
# Emscripten's node needs this to read the wasm file from disk rather than fetch it.
set(node_run ${NODE} --no-experimental-fetch)

# GoogleTest from Debian's sources (libgtest-dev ships them), built for wasm.
set(gtest_dir /usr/src/googletest/googletest)
if(NOT EXISTS ${gtest_dir}/src/gtest-all.cc)
  message(FATAL_ERROR "GoogleTest's sources are missing from ${gtest_dir}: run scripts/install-deps.sh")
endif()
add_library(sandfall_wasm_gtest STATIC ${gtest_dir}/src/gtest-all.cc ${gtest_dir}/src/gtest_main.cc)
target_include_directories(sandfall_wasm_gtest SYSTEM PUBLIC ${gtest_dir}/include PRIVATE ${gtest_dir})
target_compile_options(sandfall_wasm_gtest PRIVATE -w)

file(GLOB capi_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/capi/*_test.cpp)
add_executable(capi_tests_wasm ${capi_tests})
target_link_libraries(capi_tests_wasm PRIVATE sandfall_capi sandfall_wasm_gtest)
target_compile_definitions(capi_tests_wasm PRIVATE SANDFALL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The tests read the repository's scenes and materials file through node.
target_link_options(capi_tests_wasm PRIVATE -sNODERAWFS=1 -sALLOW_MEMORY_GROWTH=1 -sENVIRONMENT=node)
set_target_properties(capi_tests_wasm PROPERTIES SUFFIX .js)
add_test(NAME Web.CApiTestsUnderNode COMMAND ${node_run} $<TARGET_FILE:capi_tests_wasm>)

# The desktop program of the ci preset, whose worlds the web's must equal (scripts/test.sh
# builds it first).
set(SANDFALL_DESKTOP_BINARY ${PROJECT_SOURCE_DIR}/build/release/cli/sandfall
    CACHE FILEPATH "The desktop sandfall whose hashes the page must give")

# The module under node, through the page's engine.js, against the desktop program.
add_test(NAME Web.ModuleUnderNodeMatchesTheDesktop
         COMMAND ${node_run} --test --test-reporter=spec ${CMAKE_CURRENT_SOURCE_DIR}/engine_test.mjs)
# Bounded as the window's end-to-end tests are: on a machine at load 30 it took over 120 s.
set_tests_properties(Web.ModuleUnderNodeMatchesTheDesktop PROPERTIES TIMEOUT 600
  ENVIRONMENT "SANDFALL_SITE=${CMAKE_BINARY_DIR}/site;SANDFALL_BINARY=${SANDFALL_DESKTOP_BINARY}")

# The page in chromium: some 20 sessions of a player, each in a browser of its own (about 4
# minutes on a loaded machine), bounded as the window's end-to-end tests are.
add_test(NAME Web.PageInChromium
         COMMAND ${NODE} --test --test-reporter=spec ${CMAKE_CURRENT_SOURCE_DIR}/page_test.mjs)
set_tests_properties(Web.PageInChromium PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE
  ENVIRONMENT "SANDFALL_SITE=${CMAKE_BINARY_DIR}/site;SANDFALL_BINARY=${SANDFALL_DESKTOP_BINARY};SANDFALL_SHOTS=${CMAKE_CURRENT_BINARY_DIR}/shots")

# The site: its scenes, its address, a phone's layout.
add_test(NAME Web.TheSiteItsScenesItsAddressAndAPhone
         COMMAND ${NODE} --test --test-reporter=spec ${CMAKE_CURRENT_SOURCE_DIR}/site_test.mjs)
set_tests_properties(Web.TheSiteItsScenesItsAddressAndAPhone PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE
  ENVIRONMENT "SANDFALL_SITE=${CMAKE_BINARY_DIR}/site;SANDFALL_SHOTS=${CMAKE_CURRENT_BINARY_DIR}/shots")
