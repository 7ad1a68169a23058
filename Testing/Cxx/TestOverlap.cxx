// Checks ppi::TetsOverlap and ppi::OverlappingCells, which decide where the
// mapper composites per pixel. TetsOverlap (separating axes) against an
// independent test on 20000 random pairs in general position: two tetrahedra
// overlap iff a corner of one lies inside the other or an edge of one crosses
// a face of the other. Touching pairs (a shared face, edge or corner) are
// apart. OverlappingCells: none on a valid jittered grid; after one interior
// node is pushed through the opposite face of a cell around it, exactly the
// cells the all-pairs TetsOverlap finds (so the grid of boxes misses none),
// also when the cells' half-spaces are given (the mapper's faster way).
#include "ppiOverlap.h"
#include "ppiJitteredGrid.h"

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace
{
int failures = 0;

void Check(bool ok, const char* what, int trial)
{
  if (!ok)
  {
    ++failures;
    if (failures < 20)
    {
      std::printf("FAIL trial %d: %s\n", trial, what);
    }
  }
}

double Det3(const double* a, const double* b, const double* c)
{
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
    a[2] * (b[0] * c[1] - b[1] * c[0]);
}

// p strictly inside t (all four barycentric coordinates > 0)
bool Inside(const double t[4][3], const double* p)
{
  double e[3][3], q[3];
  for (int k = 0; k < 3; ++k)
  {
    for (int c = 0; c < 3; ++c)
    {
      e[k][c] = t[k + 1][c] - t[0][c];
    }
    q[k] = p[k] - t[0][k];
  }
  const double v = Det3(e[0], e[1], e[2]);
  const double b1 = Det3(q, e[1], e[2]) / v, b2 = Det3(e[0], q, e[2]) / v,
               b3 = Det3(e[0], e[1], q) / v;
  return b1 > 0 && b2 > 0 && b3 > 0 && 1 - b1 - b2 - b3 > 0;
}

// segment p-q crosses triangle abc in their interiors
bool Crosses(const double* p, const double* q, const double* a, const double* b, const double* c)
{
  double pa[3], pb[3], pc[3], pq[3];
  for (int k = 0; k < 3; ++k)
  {
    pa[k] = a[k] - p[k];
    pb[k] = b[k] - p[k];
    pc[k] = c[k] - p[k];
    pq[k] = q[k] - p[k];
  }
  // the segment's line passes inside the triangle: the three volumes agree in sign
  const double u = Det3(pq, pc, pb), v = Det3(pq, pa, pc), w = Det3(pq, pb, pa);
  if (!((u > 0 && v > 0 && w > 0) || (u < 0 && v < 0 && w < 0)))
  {
    return false;
  }
  // and p, q lie on opposite sides of the triangle's plane
  double qa[3], qb[3], qc[3];
  for (int k = 0; k < 3; ++k)
  {
    qa[k] = a[k] - q[k];
    qb[k] = b[k] - q[k];
    qc[k] = c[k] - q[k];
  }
  return Det3(pa, pb, pc) * Det3(qa, qb, qc) < 0;
}

bool Witness(const double a[4][3], const double b[4][3])
{
  const int edges[6][2] = { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 1, 2 }, { 1, 3 }, { 2, 3 } };
  const int faces[4][3] = { { 1, 2, 3 }, { 0, 2, 3 }, { 0, 1, 3 }, { 0, 1, 2 } };
  const double(*t[2])[3] = { a, b };
  for (int s = 0; s < 2; ++s)
  {
    const double(*x)[3] = t[s];
    const double(*y)[3] = t[1 - s];
    for (int k = 0; k < 4; ++k)
    {
      if (Inside(y, x[k]))
      {
        return true;
      }
    }
    for (const auto& e : edges)
    {
      for (const auto& f : faces)
      {
        if (Crosses(x[e[0]], x[e[1]], y[f[0]], y[f[1]], y[f[2]]))
        {
          return true;
        }
      }
    }
  }
  return false;
}

void Corners(const std::vector<float>& pts, const std::vector<uint32_t>& tets, size_t c, double out[4][3])
{
  for (int j = 0; j < 4; ++j)
  {
    for (int k = 0; k < 3; ++k)
    {
      out[j][k] = pts[4 * tets[4 * c + j] + k];
    }
  }
}
}

int main()
{
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int overlapping = 0;
  for (int trial = 0; trial < 20000; ++trial)
  {
    double a[4][3], b[4][3];
    const double shift = 1.5 * u(rng);
    for (int j = 0; j < 4; ++j)
    {
      for (int k = 0; k < 3; ++k)
      {
        a[j][k] = u(rng);
        b[j][k] = u(rng) + (k == 0 ? shift : 0.0);
      }
    }
    const bool expected = Witness(a, b);
    overlapping += expected;
    Check(ppi::TetsOverlap(a, b) == expected, "TetsOverlap against corners and edge crossings", trial);
    Check(ppi::TetsOverlap(b, a) == expected, "TetsOverlap symmetric", trial);
  }
  std::printf("random pairs: %d of 20000 overlap\n", overlapping);
  Check(overlapping > 2000 && overlapping < 18000, "the random pairs cover both answers", -1);

  // a valid mesh: neighbours touch, nothing overlaps
  std::vector<float> pts;
  std::vector<uint32_t> tets;
  ppi_test::JitteredGrid(7, rng, pts, tets);
  const size_t n = tets.size() / 4;
  std::vector<uint8_t> marked;
  Check(ppi::OverlappingCells(pts.data(), 4, tets.data(), n, marked) == 0, "a valid grid overlaps nowhere", -1);
  // push the centre node through the far face of a cell around it
  const uint32_t centre = (3 * 7 + 3) * 7 + 3;
  size_t around = 0;
  for (size_t c = 0; c < n && !around; ++c)
  {
    for (int j = 0; j < 4; ++j)
    {
      if (tets[4 * c + j] == centre)
      {
        double p[3] = { 0, 0, 0 };
        for (int i = 0; i < 4; ++i)
        {
          for (int k = 0; k < 3; ++k)
          {
            p[k] += i == j ? 0.0 : pts[4 * tets[4 * c + i] + k] / 3.0;
          }
        }
        for (int k = 0; k < 3; ++k)
        {
          pts[4 * centre + k] += 1.3f * static_cast<float>(p[k] - pts[4 * centre + k]);
        }
        around = c + 1;
        break;
      }
    }
  }
  const size_t found = ppi::OverlappingCells(pts.data(), 4, tets.data(), n, marked);
  // with the cells' half-spaces (the mapper's way): the same cells
  std::vector<float> centroids, planes;
  std::vector<double> spheres;
  ppi_test::CellGeometry(pts, tets, centroids, planes, spheres);
  std::vector<uint8_t> markedPlanes;
  const size_t foundPlanes = ppi::OverlappingCells(pts.data(), 4, tets.data(), n, markedPlanes, planes.data());
  size_t brute = 0;
  bool same = true;
  for (size_t c = 0; c < n; ++c)
  {
    double a[4][3];
    Corners(pts, tets, c, a);
    bool any = false;
    for (size_t m = 0; m < n && !any; ++m)
    {
      double b[4][3];
      Corners(pts, tets, m, b);
      any = m != c && ppi::TetsOverlap(a, b);
    }
    brute += any;
    same = same && (marked[c] != 0) == any;
  }
  std::printf("one node pushed through a face: %zu of %zu cells overlap (all pairs: %zu)\n", found, n, brute);
  Check(found > 0, "an inverted cell overlaps", -1);
  Check(same && found == brute, "OverlappingCells finds what all pairs find", -1);
  Check(markedPlanes == marked && foundPlanes == found, "OverlappingCells with half-spaces: the same cells", -1);
  std::printf("%s (%d failures)\n", failures ? "FAILED" : "passed", failures);
  return failures ? 1 : 0;
}
