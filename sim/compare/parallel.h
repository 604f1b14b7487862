// Row bands over the host's cores, for the image loops of the golden model and the comparison.
// A caller splits its rows into bands whose outputs are disjoint (and reduces per-band partial
// results in band order), so the result is the same bit for bit whatever the thread count and
// whichever thread ran a band: the serial run (1 thread) is the definition.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace rg1 {

// Threads the image loops use when the caller passes 0: RG1_THREADS when it holds a number
// from 1 up, else the host's hardware threads (at most 16).
inline int worker_threads() {
  if (const char* e = std::getenv("RG1_THREADS")) {
    const int n = std::atoi(e);
    if (n >= 1) return std::min(n, 64);
  }
  const unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : static_cast<int>(std::min(hw, 16u));
}

// Bands of `grain` rows over [0, rows): how many, and where band b starts and ends.
struct Bands {
  int rows = 0, grain = 1;
  int count() const { return rows <= 0 ? 0 : (rows + grain - 1) / grain; }
  int begin(int b) const { return b * grain; }
  int end(int b) const { return std::min(rows, (b + 1) * grain); }
};

// Calls fn(band, row_begin, row_end) once for every band, on up to `threads` threads (0:
// worker_threads()), the calling thread among them; bands go to whichever thread is free next,
// so uneven bands balance. The first exception a band throws is rethrown here after every
// thread has stopped.
template <typename Fn>
void for_each_band(const Bands& bands, int threads, Fn&& fn) {
  const int n = bands.count();
  if (threads <= 0) threads = worker_threads();
  threads = std::min(threads, n);
  if (threads <= 1) {
    for (int b = 0; b < n; ++b) fn(b, bands.begin(b), bands.end(b));
    return;
  }
  std::atomic<int> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&] {
    for (;;) {
      const int b = next.fetch_add(1, std::memory_order_relaxed);
      if (b >= n) return;
      try {
        fn(b, bands.begin(b), bands.end(b));
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        next.store(n, std::memory_order_relaxed);  // the rest is moot
      }
    }
  };
  std::vector<std::thread> helpers;
  helpers.reserve(static_cast<size_t>(threads - 1));
  try {
    for (int t = 1; t < threads; ++t) helpers.emplace_back(work);
  } catch (const std::system_error&) {
    // No more threads to be had: the ones running (and this one) take every band.
  }
  work();
  for (std::thread& t : helpers) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace rg1
