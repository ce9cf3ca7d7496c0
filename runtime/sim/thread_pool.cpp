#include "sim/thread_pool.h"

#if defined(__SSE__)
#include <xmmintrin.h>
#endif

namespace tarn::sim {

void enable_flush_to_zero() {
#if defined(__SSE__)
  // FTZ (bit 15) and DAZ (bit 6).
  _mm_setcsr(_mm_getcsr() | 0x8040u);
#endif
}

FlushToZeroScope::FlushToZeroScope() {
#if defined(__SSE__)
  saved_ = _mm_getcsr();
#endif
  enable_flush_to_zero();
}

FlushToZeroScope::~FlushToZeroScope() {
#if defined(__SSE__)
  _mm_setcsr(saved_);
#endif
}

ThreadPool::ThreadPool(int threads) {
  for (int w = 1; w < std::max(threads, 1); ++w)
    workers_.emplace_back([this, w] { worker_loop(w); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  start_.notify_all();
  for (std::thread& t : workers_)
    t.join();
}

namespace {
// Chunk k of n over [begin, end).
std::pair<int, int> chunk(int begin, int end, int k, int n) {
  const long long length = end - begin;
  return {begin + static_cast<int>(length * k / n), begin + static_cast<int>(length * (k + 1) / n)};
}
}  // namespace

void ThreadPool::parallel_for(int begin, int end, const std::function<void(int, int)>& body) {
  if (workers_.empty() || end - begin < 2) {
    body(begin, end);
    return;
  }
  {
    std::lock_guard lock(mutex_);
    body_ = &body;
    begin_ = begin;
    end_ = end;
    pending_ = static_cast<int>(workers_.size());
    ++generation_;
  }
  start_.notify_all();
  const auto [b, e] = chunk(begin, end, 0, threads());
  body(b, e);
  std::unique_lock lock(mutex_);
  done_.wait(lock, [this] { return pending_ == 0; });
  body_ = nullptr;
}

void ThreadPool::worker_loop(int worker) {
  enable_flush_to_zero();
  unsigned seen = 0;
  for (;;) {
    std::unique_lock lock(mutex_);
    start_.wait(lock, [&] { return stopping_ || generation_ != seen; });
    if (stopping_) return;
    seen = generation_;
    const auto* body = body_;
    const auto [b, e] = chunk(begin_, end_, worker, threads());
    lock.unlock();
    (*body)(b, e);
    lock.lock();
    if (--pending_ == 0) done_.notify_one();
  }
}

}  // namespace tarn::sim
