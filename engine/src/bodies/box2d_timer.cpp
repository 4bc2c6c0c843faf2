// Box2D's profiling timer, built in place of its own (deps/box2d/src/common/b2_timer.cpp, left
// out in cmake/box2d.cmake): a timer that reads no clock, as Box2D's own is on a platform it has
// no clock for. Box2D times every island it solves and every time of impact it computes, for
// b2World::GetProfile, which the engine never reads: in bench's bodies_busy that was about 700
// reads of the clock a step (gdb on gettimeofday: 3,540 in five steps), 24 ns each here.
#include <box2d/b2_timer.h>

b2Timer::b2Timer() = default;

void b2Timer::Reset() {}

float b2Timer::GetMilliseconds() const {
  return 0.0f;
}
