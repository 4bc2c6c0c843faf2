// Air: the coarse pressure and wind field's step (see air.h for the scheme and why it sleeps).
#include "air.h"

#include <algorithm>
#include <cmath>

namespace sandfall::detail {
namespace {

float Clamp(float value, float limit) {
  return std::min(limit, std::max(-limit, value));
}

/// How far a wind carries things in one step, air cells, within the limit.
float CarryOf(float wind) {
  return Clamp(wind * kAirCarry, kAirMaxCarry);
}

/// Exactly zero below the still threshold (also turns -0 into +0, so a state's bits depend only
/// on its values).
float Settled(float value, float still) {
  return std::abs(value) < still ? 0.0f : value;
}

}  // namespace

void Air::Resize(int world_width, int world_height) {
  w_ = (std::max(world_width, 1) + kAirCell - 1) / kAirCell;
  h_ = (std::max(world_height, 1) + kAirCell - 1) / kAirCell;
  stride_ = w_ + 2;
  cw_ = (w_ + kAirChunkSize - 1) / kAirChunkSize;
  ch_ = (h_ + kAirChunkSize - 1) / kAirChunkSize;
  live_count_ = updated_ = drive_count_ = 0;
  any_gain_.store(0);
  const size_t size = static_cast<size_t>(stride_) * static_cast<size_t>(h_ + 2);
  p_.assign(size, 0.0f), u_.assign(size, 0.0f), v_.assign(size, 0.0f);
  p2_ = p_, u2_ = u_, v2_ = v_;
  // The ring around the field is blocked: no face leads out of it (its outermost cells soak up
  // what reaches them instead).
  blocked_.assign(size, 1);
  for (int ay = 0; ay < h_; ++ay)
    for (int ax = 0; ax < w_; ++ax) blocked_[Index(ax, ay)] = 0;
  live_.assign(static_cast<size_t>(cw_ * ch_), 0);
  awake_ = live_;
  chunk_wind_.assign(live_.size(), 0.0f);
  chunk_pressure_.assign(live_.size(), 0.0f);
  drive_x_.assign(size, 0.0f), drive_y_.assign(size, 0.0f);
  drives_.assign(live_.size(), 0);
  gain_ = std::vector<std::atomic<int32_t>>(3 * size);
  gained_ = std::vector<std::atomic<uint8_t>>(live_.size());
}

float Air::PressureAround(int ax, int ay) const {
  const size_t i = Index(ax, ay), s = static_cast<size_t>(stride_);
  return std::max({std::abs(p_[i]), std::abs(p_[i - 1]), std::abs(p_[i + 1]), std::abs(p_[i - s]),
                   std::abs(p_[i + s])});
}

void Air::SetDrive(int ax, int ay, float wx, float wy) {
  const size_t i = Index(ax, ay);
  const bool was = drive_x_[i] != 0.0f || drive_y_[i] != 0.0f;
  drive_x_[i] = Clamp(wx, kAirMaxWind), drive_y_[i] = Clamp(wy, kAirMaxWind);
  const bool is = drive_x_[i] != 0.0f || drive_y_[i] != 0.0f;
  const int change = (is ? 1 : 0) - (was ? 1 : 0);
  drives_[static_cast<size_t>((ay / kAirChunkSize) * cw_ + ax / kAirChunkSize)] += change;
  drive_count_ += change;
}

void Air::Gain(int ax, int ay, float pressure, float wx, float wy) {
  const size_t i = Index(ax, ay);
  auto add = [&](size_t at, float amount) {
    const float scaled = Clamp(amount, kAirMaxPressure) * kAirGainScale;
    gain_[at].fetch_add(static_cast<int32_t>(scaled), std::memory_order_relaxed);
  };
  add(3 * i, pressure);
  add(3 * i + 1, wx);
  add(3 * i + 2, wy);
  gained_[static_cast<size_t>((ay / kAirChunkSize) * cw_ + ax / kAirChunkSize)].store(
      1, std::memory_order_relaxed);
  any_gain_.store(1, std::memory_order_relaxed);
}

// The fans' drives pull the wind of their faces towards their own; the step's gains are added.
void Air::TakeGains() {
  if (any_gain_.exchange(0, std::memory_order_relaxed) != 0) ApplyDrivesAndGains(false, true);
}

void Air::ApplyDrivesAndGains(bool drives, bool gains) {
  const size_t s = static_cast<size_t>(stride_);
  auto pull = [](float& face, float to) { face += kAirDriveGrip * (to - face); };
  for (int cy = 0; cy < ch_; ++cy) {
    for (int cx = 0; cx < cw_; ++cx) {
      const size_t k = static_cast<size_t>(cy * cw_ + cx);
      const bool driven = drives && drives_[k] != 0;
      const bool gained = gains && gained_[k].load(std::memory_order_relaxed) != 0;
      if (!driven && !gained) continue;
      if (gained) gained_[k].store(0, std::memory_order_relaxed);
      const int x1 = std::min(w_, (cx + 1) * kAirChunkSize);
      const int y1 = std::min(h_, (cy + 1) * kAirChunkSize);
      for (int ay = cy * kAirChunkSize; ay < y1; ++ay) {
        for (int ax = cx * kAirChunkSize; ax < x1; ++ax) {
          const size_t i = Index(ax, ay);
          if (driven && (drive_x_[i] != 0.0f || drive_y_[i] != 0.0f)) {
            // A fan blows through the faces on both sides of its cell.
            if (FaceOpenX(i - 1)) pull(u_[i - 1], drive_x_[i]);
            if (FaceOpenX(i)) pull(u_[i], drive_x_[i]);
            if (FaceOpenY(i - s)) pull(v_[i - s], drive_y_[i]);
            if (FaceOpenY(i)) pull(v_[i], drive_y_[i]);
            Wake(ax - 1, ay), Wake(ax, ay - 1), Wake(ax, ay);
          }
          if (!gained) continue;
          const int32_t gp = gain_[3 * i].exchange(0, std::memory_order_relaxed);
          const int32_t gx = gain_[3 * i + 1].exchange(0, std::memory_order_relaxed);
          const int32_t gy = gain_[3 * i + 2].exchange(0, std::memory_order_relaxed);
          if (gp != 0) AddPressure(ax, ay, static_cast<float>(gp) / kAirGainScale);
          if (gx != 0 || gy != 0)
            AddWind(ax, ay, static_cast<float>(gx) / kAirGainScale,
                    static_cast<float>(gy) / kAirGainScale);
        }
      }
    }
  }
}

bool Air::ActiveNear(int cx, int cy, int reach) const {
  for (int ny = std::max(0, cy - reach); ny <= std::min(ch_ - 1, cy + reach); ++ny)
    for (int nx = std::max(0, cx - reach); nx <= std::min(cw_ - 1, cx + reach); ++nx) {
      const size_t k = static_cast<size_t>(ny * cw_ + nx);
      if (live_[k] != 0 || drives_[k] != 0) return true;
    }
  return false;
}

float Air::WindX(int ax, int ay) const {
  const size_t i = Index(ax, ay);
  return 0.5f * (u_[i - 1] + u_[i]);
}

float Air::WindY(int ax, int ay) const {
  const size_t i = Index(ax, ay);
  return 0.5f * (v_[i - static_cast<size_t>(stride_)] + v_[i]);
}

void Air::Wake(int ax, int ay) {
  if (ax < 0 || ay < 0 || ax >= w_ || ay >= h_) return;
  uint8_t& live = live_[static_cast<size_t>((ay / kAirChunkSize) * cw_ + ax / kAirChunkSize)];
  live_count_ += live == 0 ? 1 : 0;
  live = 1;
}

void Air::SetBlocked(int ax, int ay, bool blocked) {
  const size_t i = Index(ax, ay);
  const size_t s = static_cast<size_t>(stride_);
  blocked_[i] = blocked ? 1 : 0;
  if (!blocked) return;
  p_[i] = 0.0f;
  u_[i] = u_[i - 1] = 0.0f;
  v_[i] = v_[i - s] = 0.0f;
}

void Air::AddPressure(int ax, int ay, float amount) {
  const size_t i = Index(ax, ay);
  if (blocked_[i] != 0) return;
  p_[i] = Settled(Clamp(p_[i] + amount, kAirMaxPressure), kAirStillPressure);
  Wake(ax, ay);
}

template <typename Change>
void Air::ChangeFaces(int ax, int ay, float wx, float wy, Change change) {
  const size_t i = Index(ax, ay);
  const size_t s = static_cast<size_t>(stride_);
  auto face = [&](std::vector<float>& winds, size_t at, bool open, float wind, int ox, int oy) {
    if (!open) return;
    winds[at] = Settled(Clamp(change(winds[at], wind), kAirMaxWind), kAirStillWind);
    Wake(ox, oy);
  };
  face(u_, i - 1, FaceOpenX(i - 1), wx, ax - 1, ay);
  face(u_, i, FaceOpenX(i), wx, ax, ay);
  face(v_, i - s, FaceOpenY(i - s), wy, ax, ay - 1);
  face(v_, i, FaceOpenY(i), wy, ax, ay);
  Wake(ax, ay);
}

void Air::BlowUpTo(int ax, int ay, float wx, float wy) {
  ChangeFaces(ax, ay, wx, wy, [](float now, float to) {
    const bool faster = to == 0.0f || (to > 0.0f ? now >= to : now <= to);
    return faster ? now : to;
  });
}

void Air::AddWind(int ax, int ay, float wx, float wy) {
  ChangeFaces(ax, ay, wx, wy, [](float now, float amount) { return now + 0.5f * amount; });
}

void Air::Clear() {
  std::fill(p_.begin(), p_.end(), 0.0f);
  std::fill(u_.begin(), u_.end(), 0.0f);
  std::fill(v_.begin(), v_.end(), 0.0f);
  std::fill(live_.begin(), live_.end(), 0);
  std::fill(chunk_wind_.begin(), chunk_wind_.end(), 0.0f);
  std::fill(chunk_pressure_.begin(), chunk_pressure_.end(), 0.0f);
  for (auto& g : gain_) g.store(0, std::memory_order_relaxed);
  for (auto& g : gained_) g.store(0, std::memory_order_relaxed);
  live_count_ = 0;
}

// Pass 1: the wind through each open face speeds up down the pressure difference across it.
void Air::PushWind(int cx, int cy) {
  const size_t s = static_cast<size_t>(stride_);
  const int x1 = std::min(w_, (cx + 1) * kAirChunkSize);
  const int y1 = std::min(h_, (cy + 1) * kAirChunkSize);
  for (int ay = cy * kAirChunkSize; ay < y1; ++ay) {
    for (int ax = cx * kAirChunkSize; ax < x1; ++ax) {
      const size_t i = Index(ax, ay);
      u_[i] = FaceOpenX(i) ? u_[i] + kAirAccel * (p_[i] - p_[i + 1]) : 0.0f;
      v_[i] = FaceOpenY(i) ? v_[i] + kAirAccel * (p_[i] - p_[i + s]) : 0.0f;
    }
  }
}

// Pass 2: each face's wind is carried along by the wind there (read back where it came from,
// between the four nearest faces) and smoothed towards its neighbours.
void Air::SmoothAndCarryWind(int cx, int cy) {
  const std::ptrdiff_t s = stride_;
  // The faces' values at a fractional offset (dx, dy) from face i, |dx|, |dy| < 1.
  auto sample = [s](const std::vector<float>& f, size_t i, float dx, float dy) {
    const int ix = dx < 0.0f ? -1 : 0, iy = dy < 0.0f ? -1 : 0;
    const float tx = dx - static_cast<float>(ix), ty = dy - static_cast<float>(iy);
    const float* a = f.data() + static_cast<std::ptrdiff_t>(i) + iy * s + ix;
    const float top = a[0] + tx * (a[1] - a[0]);
    const float bottom = a[s] + tx * (a[s + 1] - a[s]);
    return top + ty * (bottom - top);
  };
  const int x1 = std::min(w_, (cx + 1) * kAirChunkSize);
  const int y1 = std::min(h_, (cy + 1) * kAirChunkSize);
  for (int ay = cy * kAirChunkSize; ay < y1; ++ay) {
    const bool edge_row = ay == 0 || ay == h_ - 1;
    for (int ax = cx * kAirChunkSize; ax < x1; ++ax) {
      const size_t i = Index(ax, ay);
      const float keep = kAirWindKeep * (edge_row || ax == 0 || ax == w_ - 1 ? kAirEdgeKeep : 1.0f);
      if (FaceOpenX(i)) {
        // The wind across an x face: the mean of the four y faces that meet its ends.
        const float across = 0.25f * (v_[i] + v_[i + 1] + v_[i - s] + v_[i + 1 - s]);
        const float carried = sample(u_, i, -CarryOf(u_[i]), -CarryOf(across));
        const float mean = 0.25f * (u_[i - 1] + u_[i + 1] + u_[i - s] + u_[i + s]);
        u2_[i] = Settled(Clamp(keep * (carried + kAirWindSmooth * (mean - u_[i])), kAirMaxWind),
                         kAirStillWind);
      } else {
        u2_[i] = 0.0f;
      }
      if (FaceOpenY(i)) {
        const float across = 0.25f * (u_[i] + u_[i - 1] + u_[i + s] + u_[i - 1 + s]);
        const float carried = sample(v_, i, -CarryOf(across), -CarryOf(v_[i]));
        const float mean = 0.25f * (v_[i - 1] + v_[i + 1] + v_[i - s] + v_[i + s]);
        v2_[i] = Settled(Clamp(keep * (carried + kAirWindSmooth * (mean - v_[i])), kAirMaxWind),
                         kAirStillWind);
      } else {
        v2_[i] = 0.0f;
      }
    }
  }
}

// Pass 3: each cell's pressure gains what flows in through its faces and loses what flows out.
// A face's flux is worked out the same way from both sides, so the air is kept.
void Air::MovePressure(int cx, int cy) {
  const size_t s = static_cast<size_t>(stride_);
  // The pressure that flows from cell a to cell b through their face, whose wind is `wind`.
  auto flux = [this](size_t a, size_t b, float wind) {
    if ((blocked_[a] | blocked_[b]) != 0) return 0.0f;
    const float carry = Clamp(wind * kAirCarry, kAirMaxPressureCarry);
    const float carried = carry * (carry > 0.0f ? p_[a] : p_[b]);
    return kAirCompress * wind + carried + kAirPressureSmooth * (p_[a] - p_[b]);
  };
  const int x1 = std::min(w_, (cx + 1) * kAirChunkSize);
  const int y1 = std::min(h_, (cy + 1) * kAirChunkSize);
  for (int ay = cy * kAirChunkSize; ay < y1; ++ay) {
    const bool edge_row = ay == 0 || ay == h_ - 1;
    for (int ax = cx * kAirChunkSize; ax < x1; ++ax) {
      const size_t i = Index(ax, ay);
      if (blocked_[i] != 0) {
        p2_[i] = 0.0f;
        continue;
      }
      const float in = flux(i - 1, i, u_[i - 1]) + flux(i - s, i, v_[i - s]);
      const float out = flux(i, i + 1, u_[i]) + flux(i, i + s, v_[i]);
      const float keep =
          kAirPressureKeep * (edge_row || ax == 0 || ax == w_ - 1 ? kAirEdgeKeep : 1.0f);
      p2_[i] = Settled(Clamp(keep * (p_[i] + in - out), kAirMaxPressure), kAirStillPressure);
    }
  }
}

// After the passes: the chunk's new values in place; whether any is not zero.
bool Air::Settle(int cx, int cy) {
  const int x1 = std::min(w_, (cx + 1) * kAirChunkSize);
  const int y1 = std::min(h_, (cy + 1) * kAirChunkSize);
  bool live = false;
  for (int ay = cy * kAirChunkSize; ay < y1; ++ay) {
    const size_t i0 = Index(cx * kAirChunkSize, ay),
                 n = static_cast<size_t>(x1 - cx * kAirChunkSize);
    for (size_t i = i0; i < i0 + n; ++i) {
      p_[i] = p2_[i];
      live = live || p_[i] != 0.0f || u_[i] != 0.0f || v_[i] != 0.0f;
    }
  }
  return live;
}

void Air::Step(bool sleep) {
  updated_ = 0;
  const bool gains = any_gain_.exchange(0, std::memory_order_relaxed) != 0;
  if (drive_count_ != 0 || gains) ApplyDrivesAndGains(drive_count_ != 0, gains);
  if (sleep && live_count_ == 0) return;
  // The chunks to update: the live ones and their neighbours (into which a live chunk's air may
  // spread this step).
  for (int cy = 0; cy < ch_; ++cy) {
    for (int cx = 0; cx < cw_; ++cx) {
      bool awake = !sleep;
      for (int ny = std::max(0, cy - 1); ny <= std::min(ch_ - 1, cy + 1) && !awake; ++ny)
        for (int nx = std::max(0, cx - 1); nx <= std::min(cw_ - 1, cx + 1); ++nx)
          awake = awake || live_[static_cast<size_t>(ny * cw_ + nx)] != 0;
      awake_[static_cast<size_t>(cy * cw_ + cx)] = awake ? 1 : 0;
      updated_ += awake ? 1 : 0;
    }
  }
  auto each = [this](auto&& pass) {
    for (int cy = 0; cy < ch_; ++cy)
      for (int cx = 0; cx < cw_; ++cx)
        if (awake_[static_cast<size_t>(cy * cw_ + cx)] != 0) pass(cx, cy);
  };
  each([this](int cx, int cy) { PushWind(cx, cy); });
  each([this](int cx, int cy) { SmoothAndCarryWind(cx, cy); });
  each([this](int cx, int cy) {
    const int x0 = cx * kAirChunkSize, x1 = std::min(w_, x0 + kAirChunkSize);
    for (int ay = cy * kAirChunkSize; ay < std::min(h_, (cy + 1) * kAirChunkSize); ++ay) {
      const size_t i = Index(x0, ay);
      std::copy(u2_.begin() + static_cast<std::ptrdiff_t>(i),
                u2_.begin() + static_cast<std::ptrdiff_t>(i) + (x1 - x0),
                u_.begin() + static_cast<std::ptrdiff_t>(i));
      std::copy(v2_.begin() + static_cast<std::ptrdiff_t>(i),
                v2_.begin() + static_cast<std::ptrdiff_t>(i) + (x1 - x0),
                v_.begin() + static_cast<std::ptrdiff_t>(i));
    }
  });
  each([this](int cx, int cy) { MovePressure(cx, cy); });
  live_count_ = 0;
  for (int cy = 0; cy < ch_; ++cy) {
    for (int cx = 0; cx < cw_; ++cx) {
      const size_t k = static_cast<size_t>(cy * cw_ + cx);
      if (awake_[k] != 0) live_[k] = Settle(cx, cy) ? 1 : 0;
      live_count_ += live_[k];
      if (awake_[k] == 0 || live_[k] == 0) {
        chunk_wind_[k] = chunk_pressure_[k] = 0.0f;
        continue;
      }
      float wind = 0.0f, pressure = 0.0f;
      const int x0 = cx * kAirChunkSize, x1 = std::min(w_, x0 + kAirChunkSize);
      for (int ay = cy * kAirChunkSize; ay < std::min(h_, (cy + 1) * kAirChunkSize); ++ay) {
        for (int ax = x0; ax < x1; ++ax) {
          const size_t i = Index(ax, ay);
          wind = std::max({wind, std::abs(u_[i]), std::abs(v_[i])});
          pressure = std::max(pressure, std::abs(p_[i]));
        }
      }
      chunk_wind_[k] = wind, chunk_pressure_[k] = pressure;
    }
  }
}

std::vector<float> Air::State() const {
  const size_t n = static_cast<size_t>(w_) * static_cast<size_t>(h_);
  std::vector<float> state(3 * n);
  for (int ay = 0; ay < h_; ++ay) {
    for (int ax = 0; ax < w_; ++ax) {
      const size_t k = static_cast<size_t>(ay) * static_cast<size_t>(w_) + static_cast<size_t>(ax);
      const size_t i = Index(ax, ay);
      state[k] = p_[i], state[n + k] = u_[i], state[2 * n + k] = v_[i];
    }
  }
  return state;
}

bool Air::Restore(std::span<const float> state) {
  const size_t n = static_cast<size_t>(w_) * static_cast<size_t>(h_);
  if (state.size() != 3 * n) return false;
  for (float value : state)
    if (!std::isfinite(value)) return false;
  Clear();
  for (int ay = 0; ay < h_; ++ay) {
    for (int ax = 0; ax < w_; ++ax) {
      const size_t k = static_cast<size_t>(ay) * static_cast<size_t>(w_) + static_cast<size_t>(ax);
      const size_t i = Index(ax, ay);
      if (blocked_[i] != 0) continue;
      p_[i] = Settled(Clamp(state[k], kAirMaxPressure), kAirStillPressure);
      u_[i] = FaceOpenX(i) ? Settled(Clamp(state[n + k], kAirMaxWind), kAirStillWind) : 0.0f;
      v_[i] = FaceOpenY(i) ? Settled(Clamp(state[2 * n + k], kAirMaxWind), kAirStillWind) : 0.0f;
      if (p_[i] != 0.0f || u_[i] != 0.0f || v_[i] != 0.0f) Wake(ax, ay);
    }
  }
  return true;
}

}  // namespace sandfall::detail

namespace sandfall::detail {

void Air::WakeAll() {
  for (int ay = 0; ay < h_; ++ay)
    for (int ax = 0; ax < w_; ++ax) {
      const size_t i = Index(ax, ay);
      if (p_[i] != 0.0f || u_[i] != 0.0f || v_[i] != 0.0f) Wake(ax, ay);
    }
}

std::string Air::RestoreField(int field, std::span<const float> values) {
  if (values.size() != static_cast<size_t>(w_) * static_cast<size_t>(h_))
    return std::to_string(values.size()) + " values do not fit an air field of " +
           std::to_string(w_) + "x" + std::to_string(h_);
  const float limit = field == 0 ? kAirMaxPressure : kAirMaxWind;
  for (size_t k = 0; k < values.size(); ++k)
    if (!std::isfinite(values[k])) {
      // A finite value past the limit is held at it; these have no place to be held at.
      const std::string most = std::to_string(static_cast<int>(limit));
      const std::string range = field == 0
                                    ? " (a pressure is -" + most + " to " + most + " air units)"
                                    : " (a wind is -" + most + " to " + most + " cells per step)";
      return "air cell " + std::to_string(k) + " is " +
             (std::isnan(values[k]) ? "not a number" : "infinite") + range;
    }
  std::vector<float>& f = Field(field);
  const float still = field == 0 ? kAirStillPressure : kAirStillWind;
  for (int ay = 0; ay < h_; ++ay) {
    for (int ax = 0; ax < w_; ++ax) {
      const size_t i = Index(ax, ay);
      const bool open = field == 0 ? blocked_[i] == 0 : field == 1 ? FaceOpenX(i) : FaceOpenY(i);
      const float v =
          values[static_cast<size_t>(ay) * static_cast<size_t>(w_) + static_cast<size_t>(ax)];
      f[i] = open ? Settled(Clamp(v, limit), still) : 0.0f;
    }
  }
  WakeAll();
  return "";
}

void Air::ResetField(int field) {
  std::vector<float>& f = Field(field);
  std::fill(f.begin(), f.end(), 0.0f);
}

}  // namespace sandfall::detail
