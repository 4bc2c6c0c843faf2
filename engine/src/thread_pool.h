// A small pool of persistent threads that runs numbered tasks and waits for all of them.
#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace sandfall::detail {

class ThreadPool {
 public:
  /// `threads` counts the calling thread: 1 runs every task inline.
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int Size() const { return static_cast<int>(workers_.size()) + 1; }
  /// Runs task(0) .. task(count - 1) across the threads; returns when all are done.
  void Run(int count, const std::function<void(int)>& task);

 private:
  void Work();
  void Drain();

  std::vector<std::thread> workers_;
  std::mutex mutex_;  // guards sleeping on wake_
  std::condition_variable wake_;
  const std::function<void(int)>* task_ = nullptr;  // set before generation_ moves on
  int count_ = 0;
  std::atomic<int> next_{0};
  std::atomic<int> busy_{0};             // workers still in the current run
  std::atomic<uint64_t> generation_{0};  // one more for each run
  std::atomic<bool> stop_{false};
};

}  // namespace sandfall::detail
