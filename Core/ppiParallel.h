/**
 * @file ppiParallel.h
 * @brief The per-frame passes over cells split across threads, VTK-free:
 * fixed blocks of cells taken in turn by the threads (the calling one among
 * them), each block writing only its own part of the output.
 *
 * The number of threads is the hardware's, or PPI_THREADS where set (1: every
 * pass serial, as before; the benchmark compares both in one run).
 */
#ifndef ppiParallel_h
#define ppiParallel_h

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <thread>
#include <vector>

namespace ppi
{
/// The number of threads set by SetMaxThreads (0: none set).
inline std::atomic<unsigned>& MaxThreadsSetting()
{
  static std::atomic<unsigned> threads(0);
  return threads;
}

/// Threads the passes may use: SetMaxThreads's if set, else PPI_THREADS if
/// set (at least 1), else the hardware's.
inline unsigned MaxThreads()
{
  static const unsigned threads = []
  {
    const char* env = std::getenv("PPI_THREADS");
    const int set = env ? std::atoi(env) : 0;
    return set > 0 ? static_cast<unsigned>(set) : std::max(1u, std::thread::hardware_concurrency());
  }();
  const unsigned set = MaxThreadsSetting();
  return set > 0 ? set : threads;
}

/// Sets the number of threads the passes use (0: back to the default).
inline void SetMaxThreads(unsigned threads)
{
  MaxThreadsSetting() = threads;
}

/// Number of blocks ParallelFor splits n items into (grain items each, the last one fewer).
inline size_t ParallelBlocks(size_t n, size_t grain)
{
  grain = std::max<size_t>(1, grain);
  return std::max<size_t>(1, (n + grain - 1) / grain);
}

/// Calls f(block, begin, end) for each of the ParallelBlocks(n, grain)
/// blocks of [0, n) (block b: [b grain, min(n, (b + 1) grain))), on up to
/// MaxThreads() threads (the caller's among them) that each take the next
/// block left, so that a thread the machine holds back delays only its own
/// block; returns when all are done.
template <typename F>
void ParallelFor(size_t n, size_t grain, F&& f)
{
  grain = std::max<size_t>(1, grain);
  const size_t blocks = ParallelBlocks(n, grain);
  const size_t threads = std::min<size_t>(MaxThreads(), blocks);
  std::atomic<size_t> next(0);
  auto work = [&]
  {
    for (size_t b = next++; b < blocks; b = next++)
    {
      f(b, b * grain, std::min(n, (b + 1) * grain));
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(threads - 1);
  for (size_t t = 1; t < threads; ++t)
  {
    pool.emplace_back(work);
  }
  work();
  for (std::thread& t : pool)
  {
    t.join();
  }
}
}

#endif
