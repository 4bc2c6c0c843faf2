// Box2D's sinf, cosf and atan2f routed to sandfall::trig: forced into Box2D's sources and every
// file of the engine (cmake/box2d.cmake), so its inline b2Rot is one function everywhere and the
// desktop and web builds turn bodies alike.
#pragma once

// First, so that <cmath>'s `using ::sinf` and math.h's declarations are read before the names
// are taken, and later includes of them are skipped by their guards.
#include <math.h>

#include <cmath>

#include "trig.h"

#define sinf(x) ::sandfall::trig::Sin(x)
#define cosf(x) ::sandfall::trig::Cos(x)
#define atan2f(y, x) ::sandfall::trig::Atan2(y, x)
