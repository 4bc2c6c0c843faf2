# sandfall_engine: the world and its rules. Links only the standard library and threads.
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
