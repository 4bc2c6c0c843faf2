# Box2D 2.4.1 for the web build: Debian's libbox2d-dev is built for this machine, so the engine's
# bodies take Box2D compiled to WebAssembly from Debian's source package (with its patches),
# which scripts/install-web-deps.sh unpacks into web/deps/box2d. Included by engine/CMakeLists.txt;
# gives the target box2d::box2d, as Debian's package does on the desktop.
set(SANDFALL_BOX2D_DIR "${PROJECT_SOURCE_DIR}/web/deps/box2d"
    CACHE PATH "Box2D 2.4's sources (apt-get source box2d)")
if(NOT EXISTS "${SANDFALL_BOX2D_DIR}/include/box2d/box2d.h")
  message(FATAL_ERROR "Box2D's sources are not in ${SANDFALL_BOX2D_DIR}: run scripts/install-web-deps.sh")
endif()
file(GLOB_RECURSE box2d_sources ${SANDFALL_BOX2D_DIR}/src/*.cpp)
add_library(sandfall_box2d STATIC ${box2d_sources})
target_include_directories(sandfall_box2d SYSTEM PUBLIC ${SANDFALL_BOX2D_DIR}/include
                           PRIVATE ${SANDFALL_BOX2D_DIR}/src)
# Its code is not ours to warn about. No fused multiply-add, as in the engine (WebAssembly has
# none to fuse into; this keeps it so).
target_compile_options(sandfall_box2d PRIVATE -w -ffp-contract=off)
add_library(box2d::box2d ALIAS sandfall_box2d)
