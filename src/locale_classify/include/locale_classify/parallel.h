/**
 * @file parallel.h
 * @brief The one worker loop the lab's heavy parts share (bootstrap samples, distance-matrix rows).
 */
#pragma once

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace locale_classify
{
/**
 * @brief Calls work(i, on_calling_thread) once for every i in 0..count-1, spread over every thread of
 * the machine, the calling thread one of them (so a progress report made when on_calling_thread is
 * true never needs a lock of its own). The first exception stops the handing out of indices and is
 * rethrown here once all threads are done.
 */
template <typename Work>
void parallelFor(int count, Work&& work)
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
  const int helpers = std::min<int>(std::max(1u, std::thread::hardware_concurrency()) - 1, std::max(0, count - 1));
  std::vector<std::thread> threads;
  for (int t = 0; t < helpers; ++t)
    threads.emplace_back(run, false);
  run(true);
  for (auto& t : threads)
    t.join();
  if (failure)
    std::rethrow_exception(failure);
}

}  // namespace locale_classify
