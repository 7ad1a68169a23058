/**
 * @file ppiJitteredGrid.h
 * @brief A convex tetrahedral mesh for the core's tests and BenchSort, no
 * VTK: m^3 grid nodes in [-0.5, 0.5]^3, interior nodes jittered by up to 0.2
 * of a spacing, 6 tetrahedra per hexahedron; and the per-cell geometry the
 * sorter takes (centroids, half-spaces, power spheres).
 */
#ifndef ppiJitteredGrid_h
#define ppiJitteredGrid_h

#include "ppiTetra.h"

#include <cstdint>
#include <random>
#include <vector>

namespace ppi_test
{
/// pts: xyz + a spare float per node (stride 4); tets: 4 node ids per cell.
inline void JitteredGrid(int m, std::mt19937& rng, std::vector<float>& pts, std::vector<uint32_t>& tets)
{
  pts.assign(4 * static_cast<size_t>(m) * m * m, 0.0f);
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
  tets.clear();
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
}

/// Per cell: centroid (3 floats), half-spaces (16 floats), power sphere (4 doubles).
inline void CellGeometry(const std::vector<float>& pts, const std::vector<uint32_t>& tets,
  std::vector<float>& cen, std::vector<float>& pl, std::vector<double>& sp)
{
  const size_t nt = tets.size() / 4;
  cen.resize(3 * nt);
  pl.resize(16 * nt);
  sp.resize(4 * nt);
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
}
}

#endif
