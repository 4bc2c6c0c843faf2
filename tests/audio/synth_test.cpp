// The sound effects, rendered offline: silence when nothing happens, louder with more of what
// makes a sound, smooth changes, a low thump for a blast, mute, and never past full scale.
#include "sandfall/audio.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace sandfall::audio {
namespace {

constexpr int kRate = 48000;

std::vector<float> Render(Synth& s, double seconds) {
  std::vector<float> out(static_cast<size_t>(seconds * kRate));
  // In blocks, as the audio device asks for them.
  for (size_t i = 0; i < out.size(); i += 1024)
    s.Render(std::span<float>(out.data() + i, std::min<size_t>(1024, out.size() - i)));
  return out;
}

double Rms(const std::vector<float>& v, double from_s = 0, double to_s = 1e9) {
  const size_t a = static_cast<size_t>(from_s * kRate);
  const size_t b = std::min(v.size(), static_cast<size_t>(to_s * kRate));
  double sum = 0;
  for (size_t i = a; i < b; ++i) sum += static_cast<double>(v[i]) * v[i];
  return b > a ? std::sqrt(sum / static_cast<double>(b - a)) : 0;
}

/// Sign changes a second: a rough measure of how high a sound is.
double Crossings(const std::vector<float>& v, double from_s, double to_s) {
  const size_t a = static_cast<size_t>(from_s * kRate), b = static_cast<size_t>(to_s * kRate);
  int n = 0;
  for (size_t i = a + 1; i < b; ++i) n += (v[i - 1] < 0) != (v[i] < 0);
  return n / (to_s - from_s);
}

double Steady(const Scene& scene) {
  Synth s(kRate);
  s.SetScene(scene);
  return Rms(Render(s, 3), 1.5, 3);
}

TEST(Synth, IsSilentWhenNothingHappens) {
  Synth s(kRate);
  s.SetScene(Scene{});
  const std::vector<float> out = Render(s, 3);
  EXPECT_EQ(*std::max_element(out.begin(), out.end()), 0.0f);
  EXPECT_EQ(*std::min_element(out.begin(), out.end()), 0.0f);
}

TEST(Synth, FireIsHeardAndLouderTheMoreBurns) {
  const double small = Steady({.burning = 50});
  const double big = Steady({.burning = 3000});
  EXPECT_GT(small, 0.005) << "a small fire is heard";
  EXPECT_GT(big, 2.5 * small) << "a screenful of fire is much louder than a campfire";
  // Loudness saturates: ten times the fire is not ten times the noise.
  EXPECT_LT(Steady({.burning = 30000}), 1.5 * big);
}

TEST(Synth, WaterSizzleAndSplashesEachMakeASound) {
  EXPECT_GT(Steady({.flowing = 2000}), 0.02);
  EXPECT_GT(Steady({.splashing = 200}), 0.01);
  EXPECT_GT(Steady({.sizzling = 100}), 0.02);
  EXPECT_GT(Steady({.flowing = 5000}), 1.5 * Steady({.flowing = 300}));
}

TEST(Synth, SizzleIsAHissHigherThanTheFiresRoar) {
  Synth fire(kRate), sizzle(kRate);
  fire.SetScene({.burning = 3000});
  sizzle.SetScene({.sizzling = 200});
  EXPECT_GT(Crossings(Render(sizzle, 2), 1, 2), 3 * Crossings(Render(fire, 2), 1, 2));
}

TEST(Synth, LoudnessSwellsAndFadesRatherThanJumping) {
  Synth s(kRate);
  s.SetScene({.burning = 3000});
  std::vector<float> rise = Render(s, 2);
  EXPECT_LT(Rms(rise, 0, 0.02), 0.3 * Rms(rise, 1, 2)) << "the first 20 ms are still quiet";
  s.SetScene(Scene{});
  std::vector<float> fall = Render(s, 3);
  EXPECT_GT(Rms(fall, 0, 0.05), 0.5 * Rms(rise, 1, 2)) << "it does not stop dead";
  EXPECT_LT(Rms(fall, 2.5, 3), 0.002) << "but it is gone after a couple of seconds";
}

TEST(Synth, ABlastIsALowThumpThatDiesAway) {
  Synth s(kRate);
  s.Blast(100);
  const std::vector<float> out = Render(s, 3);
  float peak = 0;
  for (size_t i = 0; i < kRate / 2; ++i) peak = std::max(peak, std::fabs(out[i]));
  EXPECT_GT(peak, 0.3f);
  EXPECT_LT(Crossings(out, 0.05, 0.5), 200) << "a low tone, below 100 Hz";
  EXPECT_LT(Rms(out, 2.5, 3), 0.001);
  // A bigger blast thumps harder.
  Synth small(kRate);
  small.Blast(1);
  EXPECT_GT(Rms(out, 0, 0.3), 1.3 * Rms(Render(small, 0.3), 0, 0.3));
}

TEST(Synth, MutingSilencesWithinAFewMilliseconds) {
  Synth s(kRate);
  s.SetScene({.burning = 3000, .flowing = 3000, .sizzling = 100});
  Render(s, 1);
  s.SetMuted(true);
  EXPECT_TRUE(s.Muted());
  const std::vector<float> out = Render(s, 1);
  EXPECT_LT(Rms(out, 0.1, 1), 1e-6);
  s.SetMuted(false);
  EXPECT_GT(Rms(Render(s, 1), 0.5, 1), 0.05);
}

TEST(Synth, EverythingAtOnceStaysWithinFullScale) {
  Synth s(kRate);
  s.SetScene({.burning = 1e7, .flowing = 1e7, .splashing = 1e7, .sizzling = 1e7});
  for (int i = 0; i < 20; ++i) s.Blast(1e6);
  const std::vector<float> out = Render(s, 2);
  for (float x : out) ASSERT_LE(std::fabs(x), 1.0f);
  EXPECT_GT(Rms(out), 0.1);
}

TEST(Synth, TheSameCallsGiveTheSameSamples) {
  Synth a(kRate, 7), b(kRate, 7);
  a.SetScene({.burning = 500, .flowing = 800});
  b.SetScene({.burning = 500, .flowing = 800});
  EXPECT_EQ(Render(a, 0.5), Render(b, 0.5));
}

}  // namespace
}  // namespace sandfall::audio
