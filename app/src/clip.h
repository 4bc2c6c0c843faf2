// GIF clips of the window (F9): about 30 frames a second of the world as it is shown, each kept
// for as long as it was on screen, so a clip plays at the speed it was recorded. No SDL.
#pragma once

#include <memory>
#include <string>

#include "game.h"
#include "sandfall/io.h"

namespace sandfall::io {
class GifWriter;
}

namespace sandfall::app {

class GifClip {
 public:
  GifClip();
  ~GifClip();
  GifClip(const GifClip&) = delete;
  GifClip& operator=(const GifClip&) = delete;

  /// The frame shown at `now` (seconds): starts a clip named by the time in `folder`'s shots,
  /// or stops and saves the one recording, if `toggle` asks; else adds the frame if one is due.
  /// A world of another size ends the clip. What happens is said through `g`.
  void Frame(Game& g, const io::Image& pixels, double now);
  /// Saves the clip being recorded, if any.
  void Stop(Game& g);
  bool Recording() const { return gif_ != nullptr; }

  bool toggle = false;       // start or stop at the next frame (F9)
  std::string folder = ".";  // clips go to ShotsFolder(folder)

 private:
  void Start(Game& g, const io::Image& pixels, double now);

  std::unique_ptr<io::GifWriter> gif_;
  std::string name_;
  int w_ = 0, h_ = 0;
  double last_ = 0;  // when the last frame was added, seconds
  static constexpr double kInterval = 1.0 / 30;
};

}  // namespace sandfall::app
