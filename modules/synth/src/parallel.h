#pragma once
// A minimal parallel loop: items are handed out dynamically, but every item writes only its
// own output, so results never depend on which thread ran what.
#include <algorithm>
#include <atomic>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace recto::synth::detail {

inline int resolveThreads(int requested) {
  if (requested > 0) return requested;
  return std::max(1, int(std::thread::hardware_concurrency()));
}

/// Calls fn(i) for i in [0, count) on `threads` threads (0: all cores). The first exception
/// thrown by fn is rethrown after all threads finish.
inline void parallelFor(int count, int threads, const std::function<void(int)>& fn) {
  const int n = std::min(resolveThreads(threads), std::max(1, count));
  if (n <= 1) {
    for (int i = 0; i < count; ++i) fn(i);
    return;
  }
  std::atomic<int> next{0};
  std::exception_ptr error;
  std::mutex errorMutex;
  auto worker = [&] {
    for (;;) {
      const int i = next.fetch_add(1);
      if (i >= count) return;
      try {
        fn(i);
      } catch (...) {
        std::lock_guard lock(errorMutex);
        if (!error) error = std::current_exception();
        next.store(count);
        return;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < n; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace recto::synth::detail
