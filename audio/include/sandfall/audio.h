// sandfall audio: procedural sound effects. The window says what is on screen; the
// synthesiser turns it into samples, with no sample files and no engine or SDL dependency.
#pragma once

#include <cstdint>
#include <span>

namespace sandfall::audio {

/// What is happening on screen, as the synthesiser hears it: numbers of cells in view.
struct Scene {
  double burning = 0;    ///< cells on fire: fire particles and burning cells (crackle, roar)
  double flowing = 0;    ///< liquid cells on the move (flow, bubbles)
  double splashing = 0;  ///< liquid cells falling fast, about to land (splashes)
  double sizzling = 0;   ///< liquid cells touching fire or something red-hot (sizzle)
};

/// Mono samples from a Scene. Loudness follows the scene smoothed over about a quarter of a
/// second, so a fire swells and dies away rather than clicking on and off; the same seed and
/// the same calls give the same samples.
class Synth {
 public:
  /// `sample_rate` in samples per second (typically 48000).
  explicit Synth(int sample_rate = 48000, uint64_t seed = 1);

  /// What is on screen now; takes effect smoothly from the next sample.
  void SetScene(const Scene& scene);
  /// A blast went off: a low thump. `cells` is how much went off (1 to a few hundred cells).
  void Blast(double cells);
  /// Silences (or restores) the output, fading over a few milliseconds.
  void SetMuted(bool muted);
  bool Muted() const { return muted_; }

  /// Writes the next samples, each in -1..1.
  void Render(std::span<float> out);

  int SampleRate() const { return rate_; }

 private:
  float Noise();
  float Uniform();  // 0..1

  int rate_;
  uint64_t rng_;
  bool muted_ = false;
  // Targets from the scene (0..1 each) and their smoothed values.
  float target_[4] = {0, 0, 0, 0};
  float level_[4] = {0, 0, 0, 0};
  float gain_ = 1.0f;    // master: 0 when muted
  float smooth_, fade_;  // per-sample smoothing coefficients
  // Fire: a rumble of low-passed noise with a slow flicker, and crackles.
  float roar_lp1_ = 0, roar_lp2_ = 0, flicker_lp_ = 0;
  float crackle_env_ = 0, crackle_hp_ = 0, crackle_prev_ = 0;
  // Water: band-passed noise and bubbles (short rising tones); splashes.
  float flow_low_ = 0, flow_band_ = 0;
  float bubble_env_ = 0, bubble_phase_ = 0, bubble_freq_ = 0;
  float splash_env_ = 0, splash_low_ = 0, splash_band_ = 0;
  // Sizzle: high-passed noise with a fast random tremble.
  float sizzle_prev_ = 0, sizzle_hp_ = 0, tremble_ = 0;
  // Thump: a falling low tone and a click.
  float thump_env_ = 0, thump_phase_ = 0, thump_freq_ = 0, click_env_ = 0;
};

}  // namespace sandfall::audio
