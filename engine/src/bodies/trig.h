// Trig: float sine, cosine and arctangent that give the same bits on every build, for Box2D and
// the bodies code (libms round a few angles in a thousand differently; the web's is not glibc).
#pragma once

namespace sandfall::trig {

/// sin(x), x in radians, any float (a rolling body's angle is never wrapped). Within an ulp of
/// the correctly rounded result; odd; exact at 0 (the sign of a zero kept).
float Sin(float x);

/// cos(x), x in radians, any float. Within an ulp of the correctly rounded result; even;
/// cos(0) is 1.
float Cos(float x);

/// atan2(y, x): the angle of (x, y) from +x, in [-pi, pi], with C's rules for zeros,
/// infinities and NaNs. Within an ulp of the correctly rounded result.
float Atan2(float y, float x);

}  // namespace sandfall::trig
