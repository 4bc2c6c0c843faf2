// Synth: each sound is a few lines of filtered noise, short tones and decaying envelopes,
// shaped by levels that glide towards what the scene asks for.
#include <algorithm>
#include <cmath>

#include "sandfall/audio.h"

namespace sandfall::audio {
namespace {

constexpr float kTwoPi = 6.28318530718f;

/// Cells at which a sound reaches about two thirds of its full loudness: a small fire is
/// heard, a screenful of fire roars, and no number of cells makes it louder than full.
constexpr double kHalfLoud[4] = {400, 1500, 150, 60};  // burning, flowing, splashing, sizzling

/// The coefficient of a one-pole filter or glide with time constant `seconds`.
float Glide(double seconds, int rate) {
  return static_cast<float>(1.0 - std::exp(-1.0 / (seconds * rate)));
}
/// The same for a low-pass filter at `hz`.
float LowPass(double hz, int rate) {
  return static_cast<float>(1.0 - std::exp(-kTwoPi * hz / rate));
}
/// Per-sample factor of an envelope that decays with time constant `seconds`.
float Decay(double seconds, int rate) {
  return static_cast<float>(std::exp(-1.0 / (seconds * rate)));
}

}  // namespace

Synth::Synth(int sample_rate, uint64_t seed)
    : rate_(std::max(sample_rate, 8000)),
      rng_(seed * 0x9E3779B97F4A7C15ULL + 0x2545F4914F6CDD1DULL),
      smooth_(Glide(0.25, rate_)),
      fade_(Glide(0.01, rate_)) {}

float Synth::Uniform() {
  rng_ ^= rng_ >> 12, rng_ ^= rng_ << 25, rng_ ^= rng_ >> 27;
  return static_cast<float>((rng_ * 0x2545F4914F6CDD1DULL) >> 40) * (1.0f / 16777216.0f);
}

float Synth::Noise() {
  return 2.0f * Uniform() - 1.0f;
}

void Synth::SetScene(const Scene& s) {
  const double counts[4] = {s.burning, s.flowing, s.splashing, s.sizzling};
  for (int i = 0; i < 4; ++i)
    target_[i] = static_cast<float>(1.0 - std::exp(-std::max(0.0, counts[i]) / kHalfLoud[i]));
}

void Synth::Blast(double cells) {
  if (cells <= 0) return;
  const float strength = static_cast<float>(std::clamp(0.35 + cells / 80.0, 0.0, 1.0));
  thump_env_ = std::max(thump_env_, strength);
  click_env_ = std::max(click_env_, strength);
  thump_freq_ = 85.0f;
}

void Synth::SetMuted(bool muted) {
  muted_ = muted;
}

void Synth::Render(std::span<float> out) {
  const float r = static_cast<float>(rate_);
  // Filter and envelope coefficients (cheap to recompute per block).
  const float roar_lp = LowPass(250, rate_), flicker_lp = LowPass(4, rate_);
  const float flow_hi = LowPass(1200, rate_), flow_lo = LowPass(300, rate_);
  const float splash_hi = LowPass(5000, rate_), splash_lo = LowPass(1500, rate_);
  const float tremble_lp = LowPass(40, rate_);
  const float crackle_decay = Decay(0.003, rate_), bubble_decay = Decay(0.02, rate_);
  const float bubble_rise = static_cast<float>(std::exp(1.0 / (0.03 * rate_)));
  const float splash_decay = Decay(0.05, rate_), thump_decay = Decay(0.35, rate_);
  const float click_decay = Decay(0.008, rate_), thump_glide = Glide(0.12, rate_);
  for (float& sample : out) {
    for (int i = 0; i < 4; ++i) {
      level_[i] += (target_[i] - level_[i]) * smooth_;
      if (target_[i] == 0.0f && level_[i] < 1e-6f) level_[i] = 0.0f;  // no denormals
    }
    gain_ += ((muted_ ? 0.0f : 1.0f) - gain_) * fade_;
    if (muted_ && gain_ < 1e-6f) gain_ = 0.0f;
    const float fire = level_[0], flow = level_[1], splash = level_[2], sizzle = level_[3];
    float s = 0.0f;

    if (fire > 0.0f) {
      // Roar: a rumble that flickers a few times a second.
      roar_lp1_ += (Noise() - roar_lp1_) * roar_lp;
      roar_lp2_ += (roar_lp1_ - roar_lp2_) * roar_lp;
      flicker_lp_ += (Noise() - flicker_lp_) * flicker_lp;
      const float flick = std::clamp(1.0f + 25.0f * flicker_lp_, 0.3f, 1.7f);
      s += 2.2f * roar_lp2_ * fire * flick;
      // Crackles: sharp clicks, more of them the more burns.
      if (Uniform() < fire * 60.0f / r)
        crackle_env_ = std::max(crackle_env_, 0.3f + 0.7f * Uniform());
    }
    if (crackle_env_ > 1e-4f) {
      const float n = Noise();
      crackle_hp_ = n - crackle_prev_;
      crackle_prev_ = n;
      s += 0.3f * crackle_hp_ * crackle_env_ * (0.5f + 0.5f * fire);
      crackle_env_ *= crackle_decay;
    } else {
      crackle_env_ = 0.0f;
    }

    if (flow > 0.0f) {
      // Flow: a band of noise, and bubbles that rise in pitch as they pop.
      const float n = Noise();
      flow_band_ += (n - flow_band_) * flow_hi;
      flow_low_ += (n - flow_low_) * flow_lo;
      s += 0.9f * (flow_band_ - flow_low_) * flow;
      if (Uniform() < flow * 25.0f / r) {
        bubble_env_ = 0.5f + 0.5f * Uniform();
        bubble_freq_ = 300.0f + 900.0f * Uniform();
      }
    }
    if (bubble_env_ > 1e-4f) {
      bubble_phase_ += kTwoPi * bubble_freq_ / r;
      if (bubble_phase_ > kTwoPi) bubble_phase_ -= kTwoPi;
      bubble_freq_ = std::min(bubble_freq_ * bubble_rise, 4000.0f);
      s += 0.12f * std::sin(bubble_phase_) * bubble_env_ * (0.4f + 0.6f * flow);
      bubble_env_ *= bubble_decay;
    } else {
      bubble_env_ = 0.0f;
    }

    if (splash > 0.0f && Uniform() < splash * 30.0f / r)
      splash_env_ = std::max(splash_env_, 0.4f + 0.6f * Uniform());
    if (splash_env_ > 1e-4f) {
      const float n = Noise();
      splash_band_ += (n - splash_band_) * splash_hi;
      splash_low_ += (n - splash_low_) * splash_lo;
      s += 0.6f * (splash_band_ - splash_low_) * splash_env_ * (0.5f + 0.5f * splash);
      splash_env_ *= splash_decay;
    } else {
      splash_env_ = 0.0f;
    }

    if (sizzle > 0.0f) {
      // Sizzle: hiss that trembles quickly.
      const float n = Noise();
      sizzle_hp_ = n - sizzle_prev_;
      sizzle_prev_ = n;
      tremble_ += (Noise() - tremble_) * tremble_lp;
      const float amp = std::clamp(0.6f + 8.0f * tremble_, 0.0f, 1.6f);
      s += 0.16f * sizzle_hp_ * sizzle * amp;
    }

    if (thump_env_ > 1e-4f || click_env_ > 1e-4f) {
      // Thump: a low tone falling in pitch, with a click at its start.
      thump_freq_ += (38.0f - thump_freq_) * thump_glide;
      thump_phase_ += kTwoPi * thump_freq_ / r;
      if (thump_phase_ > kTwoPi) thump_phase_ -= kTwoPi;
      s += 0.9f * std::sin(thump_phase_) * thump_env_ + 0.3f * Noise() * click_env_;
      thump_env_ *= thump_decay;
      click_env_ *= click_decay;
    } else {
      thump_env_ = click_env_ = 0.0f;
    }

    sample = std::tanh(s) * gain_;  // a soft limit: never past full scale
  }
}

}  // namespace sandfall::audio
