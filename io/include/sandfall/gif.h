// GIF clips of a world's frames (giflib), for F9 in the window and `sandfall run --gif`.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "sandfall/io.h"

namespace sandfall::io {

/// The most a clip may hold, bytes: a frame that might take it past this is not added.
inline constexpr uint64_t kMaxGifBytes = uint64_t{1} << 30;

/// Writes frames to a GIF through a temporary file beside `path`: the clip appears under its
/// name only when Finish() succeeds, never half-written.
class GifWriter {
 public:
  /// `delay` is the time each frame shows, in hundredths of a second; `max_bytes` bounds the
  /// file.
  GifWriter(const std::string& path, int width, int height, int delay,
            uint64_t max_bytes = kMaxGifBytes);
  ~GifWriter();
  GifWriter(const GifWriter&) = delete;
  GifWriter& operator=(const GifWriter&) = delete;
  /// Adds a frame of the writer's size, quantised to a fixed 252-colour palette, shown for the
  /// writer's delay. False, and nothing added, once the clip is full (the frame could take it
  /// past its bound); the clip made so far can still be finished.
  bool Add(const Image& frame);
  /// The same, shown for `seconds`. GIF delays are whole hundredths (at least 2, as viewers
  /// play shorter ones slowly): what each frame's rounding loses is carried to the next, so a
  /// clip lasts as long as its frames' times add up to.
  bool Add(const Image& frame, double seconds);
  /// Closes the clip and puts it in place.
  void Finish();
  int Frames() const { return frames_; }
  bool Full() const { return full_; }

 private:
  struct State;
  std::unique_ptr<State> s_;
  int frames_ = 0;
  bool full_ = false;
};

}  // namespace sandfall::io
