# Box2D 2.4.1 for every build (desktop, ASan, fuzz and web alike): compiled from Debian's source
# package (with its patches), which scripts/fetch-box2d.sh unpacks into deps/box2d, rather than
# linked from libbox2d-dev, so that the same code runs everywhere and its sinf, cosf and atan2f
# are the engine's own (engine/src/bodies/trig.h): libms round some angles differently, and a
# tumbling body's path then differs between the desktop and the page. Included by
# engine/CMakeLists.txt; gives the target box2d::box2d, as Debian's package would.
set(SANDFALL_BOX2D_DIR "${PROJECT_SOURCE_DIR}/deps/box2d"
    CACHE PATH "Box2D 2.4's sources (apt-get source box2d)")
if(NOT EXISTS "${SANDFALL_BOX2D_DIR}/include/box2d/box2d.h")
  message(FATAL_ERROR "Box2D's sources are not in ${SANDFALL_BOX2D_DIR}: run scripts/install-deps.sh")
endif()

# The deterministic trig, a library of its own so that Box2D can link it.
add_library(sandfall_trig STATIC ${PROJECT_SOURCE_DIR}/engine/src/bodies/trig.cpp)
target_include_directories(sandfall_trig PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
target_compile_features(sandfall_trig PUBLIC cxx_std_20)
target_compile_options(sandfall_trig PRIVATE -ffp-contract=off)

# The rope is left out: it is the one user of expf, whose rounding also differs between libms,
# and the engine has no ropes. Box2D's other libm calls are sqrtf and floorf, exact in IEEE.
# Its profiling timer is the engine's, which reads no clock (engine/src/bodies/box2d_timer.cpp).
file(GLOB_RECURSE box2d_sources ${SANDFALL_BOX2D_DIR}/src/*.cpp)
list(FILTER box2d_sources EXCLUDE REGEX "/rope/|/b2_timer\\.cpp$")
list(APPEND box2d_sources ${PROJECT_SOURCE_DIR}/engine/src/bodies/box2d_timer.cpp)
add_library(sandfall_box2d STATIC ${box2d_sources})
target_include_directories(sandfall_box2d SYSTEM PUBLIC ${SANDFALL_BOX2D_DIR}/include
                           PRIVATE ${SANDFALL_BOX2D_DIR}/src)
# Its code is not ours to warn about. No fused multiply-add, as in the engine. The trig header
# goes PUBLIC: whatever includes Box2D's headers must see its inline b2Rot routed the same way.
target_compile_options(sandfall_box2d PRIVATE -w -ffp-contract=off
  PUBLIC "SHELL:-include ${PROJECT_SOURCE_DIR}/engine/src/bodies/trig_box2d.h")
target_link_libraries(sandfall_box2d PUBLIC sandfall_trig)
add_library(box2d::box2d ALIAS sandfall_box2d)
