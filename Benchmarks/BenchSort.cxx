// Microbenchmark of the per-frame visibility sorts (ppi::DepthSorter), no GL:
// build/bin/BenchSort [cells]. Random centroids; the topological pass runs
// without adjacency (its worst case for the priority handling).
#include "ppiSort.h"
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>
int main(int argc, char** argv)
{
  size_t n = argc > 1 ? atol(argv[1]) : 320000;
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(0, 1);
  std::vector<float> c(3 * n);
  for (auto& x : c)
    x = u(rng);
  std::vector<double> sph(4 * n);
  for (size_t i = 0; i < n; ++i)
  {
    for (int k = 0; k < 3; ++k)
      sph[4 * i + k] = c[3 * i + k];
    sph[4 * i + 3] = -0.001;
  }
  ppi::DepthSorter s;
  std::vector<uint32_t> order, prio;
  double eye[3] = { 0.5, 0.5, 5 }, dir[3] = { 0, 0, -1 };
  auto t0 = std::chrono::steady_clock::now();
  for (int r = 0; r < 5; ++r)
    s.Sort(c.data(), n, eye, dir, true, order);
  auto t1 = std::chrono::steady_clock::now();
  for (int r = 0; r < 5; ++r)
    s.SortPower(sph.data(), c.data(), n, eye, dir, true, prio);
  auto t2 = std::chrono::steady_clock::now();
  // topological with no neighbours (pure heap cost)
  std::vector<int32_t> nb(4 * n, -1);
  std::vector<float> planes(16 * n, 0.f);
  for (int r = 0; r < 5; ++r)
    s.SortTopological(planes.data(), nb.data(), n, eye, dir, true, prio, order);
  auto t3 = std::chrono::steady_clock::now();
  auto ms = [](auto a, auto b)
  { return std::chrono::duration<double, std::milli>(b - a).count() / 5; };
  std::printf("%zu cells: centroid radix %.1f ms, power (2 radix) %.1f ms, topological pass (heap, "
              "after power) %.1f ms\n",
    n, ms(t0, t1), ms(t1, t2), ms(t2, t3));
}
