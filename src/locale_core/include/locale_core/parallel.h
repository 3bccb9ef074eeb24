/**
 * @file parallel.h
 * @brief The stack's one worker loop: dataset runs, bootstrap samples, distance-matrix rows.
 */
#pragma once

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace locale_core
{
/**
 * @brief Calls work(i, on_calling_thread) once for every i in 0..count-1, spread over `threads` threads
 * (0: every thread of the machine), the calling thread one of them (so a progress report made when
 * on_calling_thread is true never needs a lock of its own). The first exception stops the handing out
 * of indices and is rethrown here once all threads are done.
 */
template <typename Work>
void parallelFor(int count, Work&& work, int threads = 0)
{
  std::atomic<int> next{ 0 };
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto run = [&](bool on_calling_thread) {
    for (int i; (i = next++) < count;)
    {
      try
      {
        work(i, on_calling_thread);
      }
      catch (...)
      {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure)
          failure = std::current_exception();
        next = count;
      }
    }
  };
  const int wanted = threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int helpers = std::min<int>(wanted - 1, std::max(0, count - 1));
  std::vector<std::thread> pool;
  for (int t = 0; t < helpers; ++t)
    pool.emplace_back(run, false);
  run(true);
  for (auto& t : pool)
    t.join();
  if (failure)
    std::rethrow_exception(failure);
}

}  // namespace locale_core
