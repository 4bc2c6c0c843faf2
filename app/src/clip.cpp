// GIF clips of the window (clip.h).
#include "clip.h"

#include <ctime>
#include <exception>

#include "files.h"
#include "sandfall/gif.h"

namespace sandfall::app {

GifClip::GifClip() = default;
GifClip::~GifClip() = default;

void GifClip::Frame(Game& g, const io::Image& pixels, double now) {
  if (gif_ && (pixels.width != w_ || pixels.height != h_)) Stop(g);  // a new world
  if (toggle) {
    toggle = false;
    if (gif_)
      Stop(g);
    else
      Start(g, pixels, now);
    return;
  }
  // Each frame is shown for as long as it was on screen: the clip plays at the speed it was
  // recorded whatever the window's frame rate.
  if (gif_ && now - last_ >= kInterval - 0.004) {
    try {
      if (!gif_->Add(pixels, now - last_)) {  // at its bound: keep what it holds
        Stop(g);
        g.Say("the clip is full: saved " + name_, 8.0);
        return;
      }
      last_ = now;
    } catch (const std::exception& e) {
      gif_.reset();
      g.Say(e.what(), 8.0);
    }
  }
}

void GifClip::Start(Game& g, const io::Image& pixels, double now) {
  char buf[64];
  const std::time_t t = std::time(nullptr);
  std::strftime(buf, sizeof buf, "sandfall-%Y%m%d-%H%M%S.gif", std::localtime(&t));
  name_ = ShotsFolder(folder) + "/" + buf;
  try {
    gif_ = std::make_unique<io::GifWriter>(name_, pixels.width, pixels.height, 3);
    w_ = pixels.width, h_ = pixels.height;
    gif_->Add(pixels, kInterval);
    last_ = now;
    g.Say("recording " + name_ + " (F9 stops)");
  } catch (const std::exception& e) {
    gif_.reset();
    g.Say(e.what(), 8.0);
  }
}

void GifClip::Stop(Game& g) {
  if (!gif_) return;
  try {
    gif_->Finish();
    g.Say("saved " + name_);
  } catch (const std::exception& e) {
    g.Say(e.what(), 8.0);
  }
  gif_.reset();
}

}  // namespace sandfall::app
