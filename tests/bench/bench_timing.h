#pragma once
// Timing for tarn-bench: each measurement is one call of the measured operation timed with
// steady_clock (the benchmark's own clock, never passed into the code under test), and suites
// report the median, 90th percentile and maximum over all samples. The median is robust to the
// odd slow sample on a shared 2-core machine; the maximum shows the worst hitch a user feels.

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

namespace tarn::bench {

struct TimingStats {
  int samples = 0;
  double median_ms = 0.0;
  double p90_ms = 0.0;
  double max_ms = 0.0;
  double min_ms = 0.0;
  double first_ms = 0.0;  // the first sample, which pays for cold caches and fresh pages
};

inline TimingStats timing_stats(std::vector<double> ms) {
  TimingStats stats;
  if (ms.empty()) return stats;
  stats.first_ms = ms.front();
  std::sort(ms.begin(), ms.end());
  const size_t n = ms.size();
  stats.samples = static_cast<int>(n);
  stats.min_ms = ms.front();
  stats.max_ms = ms.back();
  stats.median_ms = n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
  // Nearest-rank percentile.
  const size_t rank = static_cast<size_t>(std::ceil(0.9 * static_cast<double>(n)));
  stats.p90_ms = ms[std::clamp<size_t>(rank, 1, n) - 1];
  return stats;
}

// Milliseconds one call of `f` takes.
template <typename F>
double time_ms(F&& f) {
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

// CPU milliseconds the calling thread spent in one call of `f`: next to time_ms it tells work
// from waiting (for the other processes on a shared machine, or for page faults served late).
template <typename F>
double thread_cpu_ms(F&& f) {
  timespec start{};
  timespec end{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &start);
  f();
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &end);
  return 1e3 * static_cast<double>(end.tv_sec - start.tv_sec) +
         1e-6 * static_cast<double>(end.tv_nsec - start.tv_nsec);
}

}  // namespace tarn::bench
