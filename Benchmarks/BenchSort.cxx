// Microbenchmark of the per-frame visibility sorts (ppi::DepthSorter), no GL:
// build/bin/BenchSort [cells]. Random centroids; the topological pass runs
// without adjacency (its worst case for the priority handling). Then a convex
// mesh (a jittered cube grid, 6 tetrahedra per hexahedron, about as many
// cells) with its real adjacency: the default order as the mapper makes it
// each frame, the per-mesh set-up (neighbours, boundary) timed apart.
#include "ppiSort.h"
#include "ppiTetra.h"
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
    s.SortTopological(planes.data(), nb.data(), c.data(), sph.data(), n, eye, dir, true, order);
  auto t3 = std::chrono::steady_clock::now();
  auto ms = [](auto a, auto b)
  { return std::chrono::duration<double, std::milli>(b - a).count() / 5; };
  std::printf("%zu cells: centroid radix %.1f ms, power (2 radix) %.1f ms, topological (centroid, "
              "then the pass) %.1f ms\n",
    n, ms(t0, t1), ms(t1, t2), ms(t2, t3));

  // a convex mesh: m^3 jittered grid nodes, 6 (m-1)^3 tetrahedra
  const int m = static_cast<int>(std::cbrt(n / 6.0)) + 2;
  std::vector<float> pts(4 * m * m * m);
  std::uniform_real_distribution<float> jit(-0.2f, 0.2f);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j)
      for (int k = 0; k < m; ++k)
      {
        const int id = (i * m + j) * m + k, ijk[3] = { i, j, k };
        for (int a = 0; a < 3; ++a)
          pts[4 * id + a] =
            (ijk[a] + ((ijk[a] > 0 && ijk[a] < m - 1) ? jit(rng) : 0.f)) / (m - 1) - 0.5f;
      }
  std::vector<uint32_t> tets;
  const int step[3] = { m * m, m, 1 },
            perms[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 }, { 2, 0, 1 },
              { 2, 1, 0 } };
  for (int i = 0; i + 1 < m; ++i)
    for (int j = 0; j + 1 < m; ++j)
      for (int k = 0; k + 1 < m; ++k)
        for (const auto& p : perms)
        {
          const uint32_t v0 = (i * m + j) * m + k, v1 = v0 + step[p[0]], v2 = v1 + step[p[1]];
          const uint32_t t[4] = { v0, v1, v2, v2 + static_cast<uint32_t>(step[p[2]]) };
          tets.insert(tets.end(), t, t + 4);
        }
  const size_t nt = tets.size() / 4;
  std::vector<float> cen(3 * nt), pl(16 * nt);
  std::vector<double> sp(4 * nt);
  for (size_t t = 0; t < nt; ++t)
  {
    double q[4][3], g[16], centre[3], power;
    for (int k = 0; k < 4; ++k)
      for (int a = 0; a < 3; ++a)
        q[k][a] = pts[4 * tets[4 * t + k] + a];
    ppi::TetHalfSpaces(q, g);
    ppi::TetPowerSphere(q, centre, power);
    for (int a = 0; a < 3; ++a)
    {
      cen[3 * t + a] = static_cast<float>(0.25 * (q[0][a] + q[1][a] + q[2][a] + q[3][a]));
      sp[4 * t + a] = centre[a];
    }
    sp[4 * t + 3] = power;
    for (int k = 0; k < 16; ++k)
      pl[16 * t + k] = static_cast<float>(g[k]);
  }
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
    cycles +=
      s.SortTopological(pl.data(), nbr.data(), cen.data(), sp.data(), nt, ceye, cdir, true, order);
  }
  auto s3 = std::chrono::steady_clock::now();
  std::printf("convex mesh, %zu cells: per mesh: neighbours and SetMesh %.1f ms (%s, %s); per "
              "frame: default order (topological) %.1f ms, %zu cycles\n",
    nt, std::chrono::duration<double, std::milli>(s1 - s0).count(),
    s.MeshConvex() ? "convex" : "NOT CONVEX", s.MeshDelaunay() ? "Delaunay" : "not Delaunay",
    std::chrono::duration<double, std::milli>(s3 - s2).count() / reps, cycles / reps);
}
