#include "ppiOverlap.h"

#include "ppiParallel.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>

namespace ppi
{
namespace
{
using Corners = double[4][3];

void Sub(const double* p, const double* q, double* out)
{
  out[0] = p[0] - q[0];
  out[1] = p[1] - q[1];
  out[2] = p[2] - q[2];
}

void Cross(const double* u, const double* v, double* out)
{
  out[0] = u[1] * v[2] - u[2] * v[1];
  out[1] = u[2] * v[0] - u[0] * v[2];
  out[2] = u[0] * v[1] - u[1] * v[0];
}

double Dot(const double* u, const double* v)
{
  return u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
}

// Whether the axis separates a and b (their projections meet by at most
// tolerance x |axis|); a zero axis separates nothing.
bool Separates(const double* axis, const Corners& a, const Corners& b, double extent)
{
  const double length = std::sqrt(Dot(axis, axis));
  if (!(length > 0.0))
  {
    return false;
  }
  double loA = Dot(axis, a[0]), hiA = loA, loB = Dot(axis, b[0]), hiB = loB;
  for (int k = 1; k < 4; ++k)
  {
    const double pa = Dot(axis, a[k]), pb = Dot(axis, b[k]);
    loA = std::min(loA, pa);
    hiA = std::max(hiA, pa);
    loB = std::min(loB, pb);
    hiB = std::max(hiB, pb);
  }
  const double tolerance = 1e-6 * extent * length;
  return hiA - loB <= tolerance || hiB - loA <= tolerance;
}

const int Edges[6][2] = { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 1, 2 }, { 1, 3 }, { 2, 3 } };
const int Faces[4][3] = { { 1, 2, 3 }, { 0, 2, 3 }, { 0, 1, 3 }, { 0, 1, 2 } };
}

bool TetsOverlap(const double a[4][3], const double b[4][3])
{
  double lo[3], hi[3];
  for (int c = 0; c < 3; ++c)
  {
    lo[c] = hi[c] = a[0][c];
    for (int k = 0; k < 4; ++k)
    {
      lo[c] = std::min({ lo[c], a[k][c], b[k][c] });
      hi[c] = std::max({ hi[c], a[k][c], b[k][c] });
    }
  }
  const double extent = std::max({ hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2] });
  const Corners* cells[2] = { reinterpret_cast<const Corners*>(a),
    reinterpret_cast<const Corners*>(b) };
  // the face planes first: they separate most pairs that are apart
  for (const Corners* t : cells)
  {
    for (const auto& f : Faces)
    {
      double u[3], v[3], normal[3];
      Sub((*t)[f[1]], (*t)[f[0]], u);
      Sub((*t)[f[2]], (*t)[f[0]], v);
      Cross(u, v, normal);
      if (Separates(normal, *cells[0], *cells[1], extent))
      {
        return false;
      }
    }
  }
  for (const auto& ea : Edges)
  {
    double u[3];
    Sub(a[ea[1]], a[ea[0]], u);
    for (const auto& eb : Edges)
    {
      double v[3], axis[3];
      Sub(b[eb[1]], b[eb[0]], v);
      Cross(u, v, axis);
      if (Separates(axis, *cells[0], *cells[1], extent))
      {
        return false;
      }
    }
  }
  return true;
}

size_t OverlappingCells(const float* points, size_t stride, const uint32_t* tets, size_t n,
  std::vector<uint8_t>& overlapping, const float* planes)
{
  // b's corners all outside (or on) one of a's faces
  auto outsideFace = [&](size_t a, size_t b)
  {
    for (int k = 0; k < 4; ++k)
    {
      const float* h = planes + 16 * a + 4 * k;
      bool outside = true;
      for (int j = 0; j < 4 && outside; ++j)
      {
        const float* p = points + stride * tets[4 * b + j];
        outside = h[0] * p[0] + h[1] * p[1] + h[2] * p[2] + h[3] <= 1e-5f;
      }
      if (outside)
      {
        return true;
      }
    }
    return false;
  };
  overlapping.assign(n, 0);
  if (n < 2)
  {
    return 0;
  }
  // the corners of inverted (or flat) cells: those of the orientation fewer cells have
  std::vector<int8_t> sign(n);
  size_t positive = 0, negative = 0;
  for (size_t c = 0; c < n; ++c)
  {
    double e[3][3];
    const float* p0 = points + stride * tets[4 * c];
    for (int j = 0; j < 3; ++j)
    {
      const float* p = points + stride * tets[4 * c + j + 1];
      for (int k = 0; k < 3; ++k)
      {
        e[j][k] = static_cast<double>(p[k]) - p0[k];
      }
    }
    double cross[3];
    Cross(e[0], e[1], cross);
    const double volume = Dot(cross, e[2]);
    sign[c] = volume > 0 ? 1 : (volume < 0 ? -1 : 0);
    positive += volume > 0;
    negative += volume < 0;
  }
  const int8_t majority = positive >= negative ? 1 : -1;
  std::vector<uint8_t> suspect(0);
  for (size_t c = 0; c < n; ++c)
  {
    if (sign[c] != majority)
    {
      for (int j = 0; j < 4; ++j)
      {
        const size_t p = tets[4 * c + j];
        if (p >= suspect.size())
        {
          suspect.resize(p + 1, 0);
        }
        suspect[p] = 1;
      }
    }
  }
  auto shareSoundCorner = [&](size_t a, size_t b)
  {
    for (int i = 0; i < 4; ++i)
    {
      const uint32_t p = tets[4 * a + i];
      if (p < suspect.size() && suspect[p])
      {
        continue;
      }
      for (int j = 0; j < 4; ++j)
      {
        if (tets[4 * b + j] == p)
        {
          return true;
        }
      }
    }
    return false;
  };
  // each cell's bounding box, and a grid of about one bin per cell
  std::vector<float> boxes(6 * n);
  float lo[3] = { 0, 0, 0 }, hi[3] = { 0, 0, 0 };
  for (size_t c = 0; c < n; ++c)
  {
    float* box = &boxes[6 * c];
    for (int k = 0; k < 3; ++k)
    {
      box[k] = box[k + 3] = points[stride * tets[4 * c] + k];
    }
    for (int j = 1; j < 4; ++j)
    {
      const float* p = points + stride * tets[4 * c + j];
      for (int k = 0; k < 3; ++k)
      {
        box[k] = std::min(box[k], p[k]);
        box[k + 3] = std::max(box[k + 3], p[k]);
      }
    }
    for (int k = 0; k < 3; ++k)
    {
      lo[k] = c == 0 ? box[k] : std::min(lo[k], box[k]);
      hi[k] = c == 0 ? box[k + 3] : std::max(hi[k], box[k + 3]);
    }
  }
  // bins twice the cells' mean extent (measured best on a jittered grid:
  // 1.6 us a cell against 3.5 with bins of the cells' size), at most 4 per cell
  double mean = 0;
  for (size_t c = 0; c < n; ++c)
  {
    const float* box = &boxes[6 * c];
    mean += std::max({ box[3] - box[0], box[4] - box[1], box[5] - box[2] });
  }
  double binSide = std::max(2.0 * mean / n, 1e-30);
  int dims[3];
  for (int grow = 0; grow < 64; ++grow, binSide *= 1.25)
  {
    for (int k = 0; k < 3; ++k)
    {
      dims[k] = std::max(1, std::min(1024, static_cast<int>(std::ceil((hi[k] - lo[k]) / binSide))));
    }
    if (static_cast<double>(dims[0]) * dims[1] * dims[2] <= 4.0 * n)
    {
      break;
    }
  }
  auto bin = [&](float x, int k)
  {
    const double f = (x - lo[k]) / std::max(static_cast<double>(hi[k] - lo[k]), 1e-30);
    return std::min(dims[k] - 1, std::max(0, static_cast<int>(f * dims[k])));
  };
  auto binRange = [&](size_t c, int r[6])
  {
    for (int k = 0; k < 3; ++k)
    {
      r[k] = bin(boxes[6 * c + k], k);
      r[k + 3] = bin(boxes[6 * c + k + 3], k);
    }
  };
  // bins as a CSR list of cells: counts, offsets, fill
  const size_t bins = static_cast<size_t>(dims[0]) * dims[1] * dims[2];
  std::vector<uint32_t> start(bins + 1, 0), members;
  for (int pass = 0; pass < 2; ++pass)
  {
    std::vector<uint32_t> fill;
    if (pass == 1)
    {
      for (size_t b = 0; b < bins; ++b)
      {
        start[b + 1] += start[b];
      }
      members.resize(start[bins]);
      fill.assign(start.begin(), start.end() - 1);
    }
    for (size_t c = 0; c < n; ++c)
    {
      int r[6];
      binRange(c, r);
      for (int z = r[2]; z <= r[5]; ++z)
        for (int y = r[1]; y <= r[4]; ++y)
          for (int x = r[0]; x <= r[3]; ++x)
          {
            const size_t b = (static_cast<size_t>(z) * dims[1] + y) * dims[0] + x;
            if (pass == 0)
            {
              ++start[b + 1];
            }
            else
            {
              members[fill[b]++] = static_cast<uint32_t>(c);
            }
          }
    }
  }
  // each pair once (the lower cell tests it), boxes first; the marks are
  // bytes any thread may set to 1
  std::vector<std::atomic<uint8_t>> marks(n);
  for (auto& m : marks)
  {
    m.store(0, std::memory_order_relaxed);
  }
  // each pair once: tested by its lower cell, in the one bin that holds the
  // lower corner of the two boxes' intersection (no set of cells seen; the
  // bin of a max is the max of the bins)
  std::vector<int> lowBin(3 * n);
  for (size_t c = 0; c < n; ++c)
  {
    for (int k = 0; k < 3; ++k)
    {
      lowBin[3 * c + k] = bin(boxes[6 * c + k], k);
    }
  }
  ParallelFor(n, 2048, [&](size_t, size_t begin, size_t end)
    {
      std::vector<uint32_t> seen;
      for (size_t c = begin; c < end; ++c)
      {
        const float* box = &boxes[6 * c];
        Corners a;
        for (int j = 0; j < 4; ++j)
        {
          for (int k = 0; k < 3; ++k)
          {
            a[j][k] = points[stride * tets[4 * c + j] + k];
          }
        }
        int r[6];
        binRange(c, r);
        seen.clear();
        for (int z = r[2]; z <= r[5]; ++z)
          for (int y = r[1]; y <= r[4]; ++y)
            for (int x = r[0]; x <= r[3]; ++x)
            {
              const size_t b = (static_cast<size_t>(z) * dims[1] + y) * dims[0] + x;
              for (uint32_t i = start[b]; i < start[b + 1]; ++i)
              {
                const uint32_t m = members[i];
                const float* other = &boxes[6 * m];
                if (m > c && other[0] < box[3] && box[0] < other[3] && other[1] < box[4] &&
                  box[1] < other[4] && other[2] < box[5] && box[2] < other[5] &&
                  std::max(r[0], lowBin[3 * m]) == x && std::max(r[1], lowBin[3 * m + 1]) == y &&
                  std::max(r[2], lowBin[3 * m + 2]) == z)
                {
                  seen.push_back(m);
                }
              }
            }
        for (uint32_t m : seen)
        {
          if (shareSoundCorner(c, m) || (planes && (outsideFace(c, m) || outsideFace(m, c))))
          {
            continue;
          }
          Corners b;
          for (int j = 0; j < 4; ++j)
          {
            for (int k = 0; k < 3; ++k)
            {
              b[j][k] = points[stride * tets[4 * m + j] + k];
            }
          }
          if (TetsOverlap(a, b))
          {
            marks[c].store(1, std::memory_order_relaxed);
            marks[m].store(1, std::memory_order_relaxed);
          }
        }
      }
    });
  size_t count = 0;
  for (size_t c = 0; c < n; ++c)
  {
    overlapping[c] = marks[c].load(std::memory_order_relaxed);
    count += overlapping[c];
  }
  return count;
}
}
