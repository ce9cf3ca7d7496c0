#pragma once
// A fixed set of worker threads that split a range of rows between them. Each worker sets
// flush-to-zero and denormals-are-zero once: decaying waves would otherwise slow the step
// down 1.3-1.7x as heights fade into denormal floats. (The calling thread's share runs under
// HeightField's FlushToZeroScope; the pool leaves the caller's mode alone.)

#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace tarn::sim {

class ThreadPool {
 public:
  // `threads` >= 1 counts the calling thread, which always takes a share.
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }

  // Calls body(begin, end) over contiguous chunks of [begin, end), one per thread, and
  // returns when all are done.
  void parallel_for(int begin, int end, const std::function<void(int, int)>& body);

 private:
  void worker_loop(int worker);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_;
  std::condition_variable done_;
  const std::function<void(int, int)>* body_ = nullptr;
  int begin_ = 0, end_ = 0;
  unsigned generation_ = 0;
  int pending_ = 0;
  bool stopping_ = false;
};

// Sets FTZ/DAZ on the calling thread (x86 SSE control register; no-op elsewhere).
void enable_flush_to_zero();

// FTZ/DAZ on the calling thread for as long as it lives, then the previous mode again, so a
// step gives the same result whatever the caller's thread was set to before.
class FlushToZeroScope {
 public:
  FlushToZeroScope();
  ~FlushToZeroScope();
  FlushToZeroScope(const FlushToZeroScope&) = delete;
  FlushToZeroScope& operator=(const FlushToZeroScope&) = delete;

 private:
  unsigned saved_ = 0;
};

}  // namespace tarn::sim
