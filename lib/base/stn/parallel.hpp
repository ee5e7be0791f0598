#pragma once
/// Work spread over threads: each thread takes the next index until none is left.

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace stn {

/// The threads to use: `requested`, or all cores when 0.
[[nodiscard]] inline unsigned thread_count(unsigned requested) {
  return requested > 0 ? requested : std::max(1U, std::thread::hardware_concurrency());
}

/// Calls work(worker, index) for every index in [0, count) on `threads` threads; `worker` is
/// the thread's number in [0, threads), for per-thread scratch space. The first exception
/// thrown by any call is rethrown here after all threads stop.
template <typename Work>
void parallel_for(std::uint32_t count, unsigned threads, Work work) {
  threads = std::max(1U, std::min<unsigned>(threads, std::max<std::uint32_t>(count, 1)));
  std::atomic<std::uint32_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  const auto run = [&](unsigned worker) {
    try {
      for (auto i = next++; i < count && !failed; i = next++) work(worker, i);
    } catch (...) {
      const std::lock_guard lock(error_mutex);
      if (!error) error = std::current_exception();
      failed = true;
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(run, t);
  run(0);
  for (auto& thread : pool) thread.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace stn
