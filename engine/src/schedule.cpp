// The step's schedule: the stripes of two passes handed to the threads, busiest first, each
// stripe of the second pass once its neighbours of the first are done; then the step's end.
#include <algorithm>
#include <atomic>
#include <functional>
#include <thread>
#include <vector>

#include "world_impl.h"

namespace sandfall {

using detail::Chunk;
using detail::Rect;
using detail::StepContext;

void World::Impl::StepOnce() {
  air.Pass(grid, tables(), step, def.seed, def.sleep,
           [&](const detail::Rect& r) { MarkCells(r.x0, r.y0, r.x1, r.y1, /*and_next=*/true); });
  const bool bodies_step = def.bodies && bodies.Before(BodiesHostMaker());
  const uint64_t step_key = detail::Mix64(def.seed ^ detail::Mix64(step + 0x5eedULL));
  // The direction of each row and which stripes go first are drawn anew each step: a fixed
  // alternation would meet events that repeat with the step's parity (particles falling in
  // lockstep do) always in the same order, and bias them to one side.
  rightward.resize(static_cast<size_t>(grid.h));
  for (int y = 0; y < grid.h; y += 64) {
    const uint64_t bits =
        detail::Mix64(step_key + static_cast<uint64_t>(y) * 0x9e3779b97f4a7c15ULL);
    for (int i = 0; i < 64 && y + i < grid.h; ++i)
      rightward[static_cast<size_t>(y + i)] = static_cast<uint8_t>((bits >> i) & 1);
  }
  const uint64_t draw = detail::Mix64(step_key ^ 0xf1e2d3c4b5a69788ULL);
  const int first = static_cast<int>(draw & 1);
  const int offset = static_cast<int>((draw >> 1) % detail::kStripeWidth);
  const int count = (grid.w + offset + detail::kStripeWidth - 1) / detail::kStripeWidth;
  // Only stripes with something marked take part, and in the second pass their neighbours
  // (which the first pass may mark): a sleeping world wakes no thread.
  const int here = static_cast<int>(step & 1);
  std::vector<int> marked(static_cast<size_t>(grid.cw), def.sleep ? 0 : 1);
  if (def.sleep)
    for (int cy = 0; cy < grid.ch; ++cy)
      for (int cx = 0; cx < grid.cw; ++cx) {
        const Chunk& k = grid.ChunkAt(cx, cy);
        if (!k.pending[here][0].Empty() || !k.pending[here][1].Empty())
          ++marked[static_cast<size_t>(cx)];
      }
  auto work_of = [&](int j) {
    const int lo = std::max(0, j * detail::kStripeWidth - offset) / kChunkSize;
    const int hi = std::min(grid.w - 1, (j + 1) * detail::kStripeWidth - offset - 1) / kChunkSize;
    int work = 0;
    for (int cx = lo; cx <= hi; ++cx) work += marked[static_cast<size_t>(cx)];
    return work;
  };
  // Both passes go to the threads as one run, each pass busiest first, so that no thread is
  // left with a big one at the end. A stripe of the second pass touches only the two of the
  // first beside it, and waits for those alone: it may start while the first pass is still
  // at work further along. (Stripes that do not touch can run in any order, or at once: it
  // never changes the result.)
  std::vector<std::pair<int, int>> stripes;  // (marked chunks, stripe)
  for (int j = first; j < count; j += 2)
    if (const int work = work_of(j); work > 0) stripes.emplace_back(work, j);
  std::sort(stripes.begin(), stripes.end(), std::greater<>());
  const size_t first_pass = stripes.size();
  for (size_t j = 0; j < static_cast<size_t>(count); ++j) stripe_done[j].store(1);
  for (const auto& [work, j] : stripes) stripe_done[static_cast<size_t>(j)].store(0);
  for (int j = first ^ 1; j < count; j += 2) {
    const int work = work_of(j);
    const bool beside = (j > 0 && stripe_done[static_cast<size_t>(j - 1)].load() == 0) ||
                        (j + 1 < count && stripe_done[static_cast<size_t>(j + 1)].load() == 0);
    if (work > 0 || beside) stripes.emplace_back(work, j);
  }
  std::sort(stripes.begin() + static_cast<std::ptrdiff_t>(first_pass), stripes.end(),
            std::greater<>());
  for (StepStats& st : stripe_stats) st = StepStats{};
  for (size_t i = 0; i < stripes.size(); ++i) stripe_claimed[i].store(0);
  std::atomic<size_t> next{0};
  auto ready = [&](int j) {
    return (j == 0 || stripe_done[static_cast<size_t>(j - 1)].load(std::memory_order_acquire)) &&
           (j + 1 == count ||
            stripe_done[static_cast<size_t>(j + 1)].load(std::memory_order_acquire));
  };
  // Each thread takes stripes of the first pass while there are any, then the busiest stripe
  // of the second whose neighbours are done. No more threads than stripes (and the bodies'
  // physics): a sleeping world wakes none. The bodies' physics (WorldBodies::Physics) goes to the
  // first thread to start, and reads and writes nothing the stripes do: where it runs, and when,
  // never changes the result.
  std::atomic<bool> physics_taken{!bodies_step};
  const int tasks = static_cast<int>(stripes.size()) + (bodies_step ? 1 : 0);
  pool->Run(std::min(pool->Size(), tasks), [&](int) {
    if (!physics_taken.exchange(true)) bodies.Physics();
    for (size_t i = next.fetch_add(1); i < first_pass; i = next.fetch_add(1)) {
      const int j = stripes[i].second;
      UpdateStripe(j, offset, step_key);
      stripe_done[static_cast<size_t>(j)].store(1, std::memory_order_release);
    }
    for (;;) {
      bool left = false, ran = false;
      for (size_t i = first_pass; i < stripes.size() && !ran; ++i) {
        if (stripe_claimed[i].load() != 0) continue;
        left = true;
        const int j = stripes[i].second;
        if (ready(j) && stripe_claimed[i].exchange(1) == 0) {
          UpdateStripe(j, offset, step_key);
          ran = true;
        }
      }
      if (!left) return;
      if (!ran) std::this_thread::yield();
    }
  });
  air.field.TakeGains();  // what the particles gave the air, in it before the step ends
  stats = StepStats{};
  stats.air_chunks_awake = air.field.ChunksUpdated();
  stats.bodies_refused = bodies.Refused();
  for (const StepStats& s : stripe_stats) {
    stats.chunks_awake += s.chunks_awake;
    stats.cells_visited += s.cells_visited;
    stats.charges += s.charges;
  }
  grid.charged = stats.charges > 0;
  if (stats.chunks_awake > 64) {
    pool->Run(grid.ch, [&](int cy) { EndStep(cy); });
  } else {
    for (int cy = 0; cy < grid.ch; ++cy) EndStep(cy);
  }
  ++step;
  // The bodies are written back after the step's end, so that what they push aside and where
  // they go is marked for the next step, whose cells' step is the first to see them there.
  if (bodies_step) bodies.After();
}

/// After both passes, for chunk row `cy`: forget who moved (every moved flag lies in a chunk
/// that was updated or is marked), and drop this step's marks: whatever they still cover was
/// marked for the next step too. Rows of the moved flags that need clearing are cleared whole.
void World::Impl::EndStep(int cy) {
  const int here = static_cast<int>(step & 1);
  int b0 = grid.w, b1 = -1;
  for (int cx = 0; cx < grid.cw; ++cx) {
    Chunk& k = grid.ChunkAt(cx, cy);
    bool marked = false;
    for (const auto& parity : k.pending)
      for (const Rect& r : parity) marked = marked || !r.Empty();
    k.pending[here][0] = k.pending[here][1] = Rect{};
    if (!k.updated && !marked) continue;
    k.updated = false;
    b0 = std::min(b0, k.x0), b1 = std::max(b1, k.x1);
  }
  if (b1 < b0) return;
  const int y1 = std::min(grid.h, (cy + 1) * kChunkSize);
  for (int y = cy * kChunkSize; y < y1; ++y)
    std::memset(&grid.moved.origin[grid.Index(b0, y)], 0, static_cast<size_t>(b1 - b0 + 1));
}

}  // namespace sandfall
