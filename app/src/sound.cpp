// Sound: an SDL audio device of mono float samples, filled from the callback; the main thread
// passes the scene in under the device's lock.
#include "sound.h"

#include <SDL.h>

namespace sandfall::app {

Sound::Sound() = default;

Sound::~Sound() {
  Close();
}

void Sound::Close() {
  if (device_ == 0) return;
  SDL_CloseAudioDevice(device_);
  device_ = 0;
  SDL_QuitSubSystem(SDL_INIT_AUDIO);
}

bool Sound::Open(std::string& why) {
  if (SDL_InitSubSystem(SDL_INIT_AUDIO) != 0) {
    why = SDL_GetError();
    return false;
  }
  SDL_AudioSpec want{}, have{};
  want.freq = 48000;
  want.format = AUDIO_F32SYS;
  want.channels = 1;
  want.samples = 1024;  // about 21 ms: short enough that a thump lands with its blast
  want.callback = &Sound::Callback;
  want.userdata = this;
  // The synthesiser is made for whatever rate the device runs at; SDL converts the format.
  device_ = SDL_OpenAudioDevice(nullptr, 0, &want, &have, SDL_AUDIO_ALLOW_FREQUENCY_CHANGE);
  if (device_ == 0) {
    why = SDL_GetError();
    SDL_QuitSubSystem(SDL_INIT_AUDIO);
    return false;
  }
  synth_ = std::make_unique<audio::Synth>(have.freq);
  SDL_PauseAudioDevice(device_, 0);
  return true;
}

void Sound::Update(const audio::Scene& scene, double blast, bool muted) {
  if (device_ == 0) return;
  SDL_LockAudioDevice(device_);
  synth_->SetScene(scene);
  synth_->Blast(blast);
  synth_->SetMuted(muted);
  SDL_UnlockAudioDevice(device_);
}

void Sound::Callback(void* self, unsigned char* stream, int bytes) {
  auto* s = static_cast<Sound*>(self);
  s->synth_->Render(std::span<float>(reinterpret_cast<float*>(stream),
                                     static_cast<size_t>(bytes) / sizeof(float)));
}

}  // namespace sandfall::app
