# sandfall_engine: the world and its rules. Links only the standard library, threads and Box2D.
find_package(Threads REQUIRED)
add_library(sandfall_engine
  src/materials.cpp
  src/material_keys.cpp
  src/world.cpp
  src/schedule.cpp
  src/sweep.cpp
  src/paint.cpp
  src/layers.cpp
  src/motion.cpp
  src/powders.cpp
  src/liquids.cpp
  src/gases.cpp
  src/fire.cpp
  src/heat.cpp
  src/air.cpp
  src/air_system.cpp
  src/world_bodies.cpp
  src/behaviors.cpp
  src/electricity.cpp
  src/thread_pool.cpp
)
target_include_directories(sandfall_engine PUBLIC include PRIVATE src)
target_link_libraries(sandfall_engine PUBLIC Threads::Threads)
target_compile_features(sandfall_engine PUBLIC cxx_std_20)
# Temperatures are floats: no fused multiply-add, so every machine and compiler computes the
# same heat flow, bit for bit.
target_compile_options(sandfall_engine PRIVATE -ffp-contract=off)

# Rigid bodies: pieces, their shapes, placement and the Box2D world. Box2D 2.4 (v3 is
# another, C API), compiled from Debian's source package for every build, with the engine's own
# sinf, cosf and atan2f (cmake/box2d.cmake). Built like the rest of the engine:
# -ffp-contract=off, no -march=native.
include(${PROJECT_SOURCE_DIR}/cmake/box2d.cmake)
target_sources(sandfall_engine PRIVATE
  src/bodies/pieces.cpp
  src/bodies/shapes.cpp
  src/bodies/placement.cpp
  src/bodies/physics.cpp
  src/bodies/shatter.cpp
  src/bodies/search.cpp
  src/bodies.cpp
  src/bodies_write.cpp
  src/bodies_buoyancy.cpp
  src/bodies_break.cpp
)
target_link_libraries(sandfall_engine PRIVATE box2d::box2d)
