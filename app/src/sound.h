// The sound output: SDL's audio device fed by the synthesiser (audio/). The only part of the
// sound that knows SDL; without a device the game goes on silent.
#pragma once

#include <memory>
#include <string>

#include "sandfall/audio.h"

namespace sandfall::app {

class Sound {
 public:
  Sound();
  ~Sound();
  Sound(const Sound&) = delete;
  Sound& operator=(const Sound&) = delete;
  /// Opens the default audio device; false (with the reason in `why`) if there is none.
  bool Open(std::string& why);
  bool open() const { return device_ != 0; }
  /// Closes the device (before SDL_Quit).
  void Close();
  /// What is on screen now, blasts since the last call, and whether the player muted it.
  void Update(const audio::Scene& scene, double blast, bool muted);

 private:
  static void Callback(void* self, unsigned char* stream, int bytes);
  unsigned device_ = 0;
  std::unique_ptr<audio::Synth> synth_;
};

}  // namespace sandfall::app
