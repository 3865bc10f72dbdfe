// parallel_for: runs body(begin, end) over [0, count) in contiguous chunks on worker threads.
// Chunks are fixed by count and thread count only, so results written per index are the same
// for any thread count.
#pragma once
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <exception>
#include <thread>
#include <vector>
#ifdef __linux__
#include <sched.h>
#endif

namespace spax {

// The cores this process may run on (its CPU affinity: taskset, a Slurm allocation, mpirun's
// binding), which can be fewer than the machine's.
inline unsigned usable_cores() {
#ifdef __linux__
  cpu_set_t cores;
  if (sched_getaffinity(0, sizeof cores, &cores) == 0 && CPU_COUNT(&cores) > 0) return static_cast<unsigned>(CPU_COUNT(&cores));
#endif
  return std::max(1u, std::thread::hardware_concurrency());
}

// All usable cores, or $SPAX_THREADS when set to a positive number (for shared machines and benchmarks).
inline unsigned default_thread_count() {
  if (const char* env = std::getenv("SPAX_THREADS")) {
    const long n = std::strtol(env, nullptr, 10);
    if (n > 0 && n <= 4096) return static_cast<unsigned>(n);
  }
  return usable_cores();
}

template <typename Body>
void parallel_for(std::size_t count, Body&& body, unsigned threads = default_thread_count()) {
  threads = static_cast<unsigned>(std::min<std::size_t>(std::max(1u, threads), std::max<std::size_t>(count, 1)));
  if (threads == 1) {
    body(std::size_t(0), count);
    return;
  }
  std::vector<std::thread> workers;
  std::vector<std::exception_ptr> errors(threads);
  for (unsigned t = 0; t < threads; ++t) {
    const std::size_t begin = count * t / threads, end = count * (t + 1) / threads;
    workers.emplace_back([&, t, begin, end] {
      try {
        body(begin, end);
      } catch (...) {
        errors[t] = std::current_exception();
      }
    });
  }
  for (auto& w : workers) w.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

// Like parallel_for, but threads take chunks of `grain` indices in turn from a shared counter,
// so uneven work (texels with many samples, several starts) stays balanced. body(begin, end)
// must write only per-index results for the outcome to be independent of the schedule.
template <typename Body>
void parallel_for_dynamic(std::size_t count, std::size_t grain, Body&& body, unsigned threads = default_thread_count()) {
  grain = std::max<std::size_t>(grain, 1);
  const std::size_t chunks = (count + grain - 1) / grain;
  std::atomic<std::size_t> next{0};
  parallel_for(
      std::min<std::size_t>(threads, std::max<std::size_t>(chunks, 1)),
      [&](std::size_t, std::size_t) {
        for (std::size_t c; (c = next.fetch_add(1)) < chunks;) body(c * grain, std::min(count, (c + 1) * grain));
      },
      threads);
}

}  // namespace spax
