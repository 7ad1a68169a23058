// Microbenchmark of the per-frame visibility sorts (ppi::DepthSorter), no GL:
// build/bin/BenchSort [cells]. Random centroids; the topological pass runs
// without adjacency (its worst case for the priority handling). Then a convex
// mesh (a jittered cube grid, 6 tetrahedra per hexahedron, about as many
// cells) with its real adjacency: the default order as the mapper makes it
// each frame, the per-mesh set-up (neighbours, boundary) timed apart.
#include "ppiJitteredGrid.h"
#include "ppiSort.h"
#include <chrono>
#include <cmath>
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
    s.SortTopological(
      nullptr, nullptr, planes.data(), nb.data(), c.data(), sph.data(), n, eye, dir, true, order);
  auto t3 = std::chrono::steady_clock::now();
  auto ms = [](auto a, auto b)
  { return std::chrono::duration<double, std::milli>(b - a).count() / 5; };
  std::printf("%zu cells: centroid radix %.1f ms, power (2 radix) %.1f ms, topological (centroid, "
              "then the pass) %.1f ms\n",
    n, ms(t0, t1), ms(t1, t2), ms(t2, t3));

  // a convex mesh: m^3 jittered grid nodes, 6 (m-1)^3 tetrahedra
  const int m = static_cast<int>(std::cbrt(n / 6.0)) + 2;
  std::vector<float> pts, cen, pl;
  std::vector<uint32_t> tets;
  std::vector<double> sp;
  ppi_test::JitteredGrid(m, rng, pts, tets);
  ppi_test::CellGeometry(pts, tets, cen, pl, sp);
  const size_t nt = tets.size() / 4;
  std::vector<int32_t> nbr;
  auto s0 = std::chrono::steady_clock::now();
  ppi::TetNeighbors(tets.data(), nt, nbr, pl.data());
  s.SetMesh(pts.data(), 4, tets.data(), sp.data(), nbr.data(), nt);
  auto s1 = std::chrono::steady_clock::now();
  double ceye[3] = { 0.3, 0.4, 3.0 }, cdir[3] = { -0.1, -0.13, -1.0 };
  size_t cycles = 0;
  const int reps = 10;
  auto s2 = std::chrono::steady_clock::now();
  for (int r = 0; r < reps; ++r)
  {
    ceye[0] = 0.3 + 1e-3 * r;
    cycles += s.SortTopological(pts.data(), tets.data(), pl.data(), nbr.data(), cen.data(),
      sp.data(), nt, ceye, cdir, true, order);
  }
  auto s3 = std::chrono::steady_clock::now();
  std::printf("convex mesh, %zu cells: per mesh: neighbours and SetMesh %.1f ms (%s, %s); per "
              "frame: default order (topological) %.1f ms, %zu cycles\n",
    nt, std::chrono::duration<double, std::milli>(s1 - s0).count(),
    s.MeshConvex() ? "convex" : "NOT CONVEX", s.MeshDelaunay() ? "Delaunay" : "not Delaunay",
    std::chrono::duration<double, std::milli>(s3 - s2).count() / reps, cycles / reps);
}
