#include "ppiSort.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <functional>

namespace ppi
{
namespace
{
uint32_t FarthestFirstKey(float depth)
{
  uint32_t bits;
  std::memcpy(&bits, &depth, sizeof(bits));
  // order-preserving map of floats to unsigned, then inverted: farthest first
  bits = (bits & 0x80000000u) ? ~bits : (bits | 0x80000000u);
  return ~bits;
}
}

void DepthSorter::Sort(const float* centroids, size_t n, const double eye[3],
  const double direction[3], bool perspective, std::vector<uint32_t>& order)
{
  this->Keys.resize(n);
  this->KeysTmp.resize(n);
  this->OrderTmp.resize(n);
  order.resize(n);
  const float e[3] = { static_cast<float>(eye[0]), static_cast<float>(eye[1]),
    static_cast<float>(eye[2]) };
  const float d[3] = { static_cast<float>(direction[0]), static_cast<float>(direction[1]),
    static_cast<float>(direction[2]) };
  for (size_t i = 0; i < n; ++i)
  {
    const float* c = centroids + 3 * i;
    float depth;
    if (perspective)
    {
      const float x = c[0] - e[0], y = c[1] - e[1], z = c[2] - e[2];
      depth = x * x + y * y + z * z;
    }
    else
    {
      depth = c[0] * d[0] + c[1] * d[1] + c[2] * d[2];
    }
    this->Keys[i] = FarthestFirstKey(depth);
    order[i] = static_cast<uint32_t>(i);
  }
  this->RadixSort(order);
}

void DepthSorter::SortPower(const double* spheres, const float* centroids, size_t n,
  const double eye[3], const double direction[3], bool perspective, std::vector<uint32_t>& order)
{
  // centroid order first: the stable radix sort keeps it among equal power
  // distances (cospherical cells, e.g. a tetrahedralized hexahedron)
  this->Sort(centroids, n, eye, direction, perspective, order);
  this->OrderTmp2.assign(order.begin(), order.end());
  const double e2 = eye[0] * eye[0] + eye[1] * eye[1] + eye[2] * eye[2];
  for (size_t j = 0; j < n; ++j)
  {
    const uint32_t i = this->OrderTmp2[j];
    const double* c = spheres + 4 * i;
    double depth;
    if (perspective)
    {
      depth = e2 - 2.0 * (eye[0] * c[0] + eye[1] * c[1] + eye[2] * c[2]) + c[3];
    }
    else
    {
      depth = c[0] * direction[0] + c[1] * direction[1] + c[2] * direction[2];
    }
    this->Keys[j] = FarthestFirstKey(static_cast<float>(depth));
  }
  this->RadixSort(order);
}

size_t DepthSorter::MemoryBytes() const
{
  return 4 * (this->Priority.capacity() + this->Rank.capacity() + this->Heap.capacity() +
           this->InDegree.capacity() + this->Keys.capacity() + this->KeysTmp.capacity() +
           this->OrderTmp.capacity() + this->OrderTmp2.capacity()) +
    this->Behind.capacity();
}

void DepthSorter::RadixSort(std::vector<uint32_t>& order)
{
  const size_t n = order.size();
  // three stable passes of 11 bits
  uint32_t* keys = this->Keys.data();
  uint32_t* keysOut = this->KeysTmp.data();
  uint32_t* vals = order.data();
  uint32_t* valsOut = this->OrderTmp.data();
  for (int shift = 0; shift < 32; shift += 11)
  {
    size_t count[2049] = { 0 };
    for (size_t i = 0; i < n; ++i)
    {
      ++count[((keys[i] >> shift) & 2047u) + 1];
    }
    for (int b = 0; b < 2048; ++b)
    {
      count[b + 1] += count[b];
    }
    for (size_t i = 0; i < n; ++i)
    {
      const size_t dst = count[(keys[i] >> shift) & 2047u]++;
      keysOut[dst] = keys[i];
      valsOut[dst] = vals[i];
    }
    std::swap(keys, keysOut);
    std::swap(vals, valsOut);
  }
  // three passes: the result sits in the scratch buffers
  if (vals != order.data())
  {
    std::memcpy(order.data(), vals, n * sizeof(uint32_t));
  }
}
}

namespace ppi
{
void TetNeighbors(
  const uint32_t* tets, size_t n, std::vector<int32_t>& neighbors, const float* planes)
{
  struct Face
  {
    std::array<uint32_t, 3> Ids;
    uint32_t Slot; // 4 * cell + face
    bool operator<(const Face& o) const { return this->Ids < o.Ids; }
  };
  std::vector<Face> faces(4 * n);
  for (size_t c = 0; c < n; ++c)
  {
    for (int k = 0; k < 4; ++k)
    {
      Face& f = faces[4 * c + k];
      for (int j = 0, m = 0; j < 4; ++j)
      {
        if (j != k)
        {
          f.Ids[m++] = tets[4 * c + j];
        }
      }
      std::sort(f.Ids.begin(), f.Ids.end());
      f.Slot = static_cast<uint32_t>(4 * c + k);
    }
  }
  std::sort(faces.begin(), faces.end());
  neighbors.assign(4 * n, -1);
  for (size_t i = 0; i < faces.size();)
  {
    size_t j = i + 1;
    while (j < faces.size() && faces[j].Ids == faces[i].Ids)
    {
      ++j;
    }
    // the gradients of the two cells' barycentric coordinates across the face
    // point into each cell: the same way if both lie on one side
    const float* g0 = planes ? planes + 4 * faces[i].Slot : nullptr;
    const float* g1 = planes ? planes + 4 * faces[i + 1].Slot : nullptr;
    const bool folded = j - i == 2 && planes &&
      static_cast<double>(g0[0]) * g1[0] + static_cast<double>(g0[1]) * g1[1] +
          static_cast<double>(g0[2]) * g1[2] > 0;
    if (j - i == 2)
    {
      neighbors[faces[i].Slot] = folded ? -2 : static_cast<int32_t>(faces[i + 1].Slot / 4);
      neighbors[faces[i + 1].Slot] = folded ? -2 : static_cast<int32_t>(faces[i].Slot / 4);
    }
    i = j;
  }
}

size_t DepthSorter::SortTopological(const float* planes, const int32_t* neighbors,
  const float* centroids, size_t n, const double eye[3], const double direction[3],
  bool perspective, std::vector<uint32_t>& order)
{
  std::vector<uint32_t>& priority = this->Priority;
  this->Sort(centroids, n, eye, direction, perspective, priority);
  this->Rank.resize(n);
  for (size_t r = 0; r < n; ++r)
  {
    this->Rank[priority[r]] = static_cast<uint32_t>(r);
  }
  // edges: cell -> the neighbours in front of it (the eye is outside their shared face)
  this->InDegree.assign(n, 0);
  this->Behind.assign(n, 0);
  for (size_t c = 0; c < n; ++c)
  {
    for (int k = 0; k < 4; ++k)
    {
      const int32_t nb = neighbors[4 * c + k];
      if (nb < 0)
      {
        continue;
      }
      const float* g = planes + 16 * c + 4 * k;
      const double side = perspective
        ? g[0] * eye[0] + g[1] * eye[1] + g[2] * eye[2] + g[3]
        : -(g[0] * direction[0] + g[1] * direction[1] + g[2] * direction[2]);
      if (side < 0)
      {
        this->Behind[c] |= static_cast<uint8_t>(1u << k);
        ++this->InDegree[nb];
      }
    }
  }
  // Kahn's algorithm, the free cell first in priority order first. Free cells
  // ahead of the scan position are only flagged (the scan finds them); a heap
  // holds just those freed behind it. When the priority order is nearly
  // consistent with adjacency (the centroid order on well-shaped meshes), the
  // heap stays almost empty and the pass is linear.
  order.clear();
  order.reserve(n);
  this->Heap.clear();
  auto later = [this](uint32_t a, uint32_t b) { return this->Rank[a] > this->Rank[b]; };
  size_t scan = 0;  // priority position: every free cell ahead of it is flagged free
  size_t oldest = 0; // priority position of the first cell not yet output
  size_t cycles = 0;
  auto release = [&](uint32_t c) {
    if (this->Rank[c] < scan)
    {
      this->Heap.push_back(c);
      std::push_heap(this->Heap.begin(), this->Heap.end(), later);
    }
  };
  while (order.size() < n)
  {
    // the first free cell at or after the scan position
    while (scan < n && this->InDegree[priority[scan]] != 0)
    {
      ++scan;
    }
    uint32_t c;
    if (!this->Heap.empty() && (scan >= n || this->Rank[this->Heap.front()] < scan))
    {
      std::pop_heap(this->Heap.begin(), this->Heap.end(), later);
      c = this->Heap.back();
      this->Heap.pop_back();
    }
    else if (scan < n)
    {
      c = priority[scan++];
    }
    else
    {
      // a cycle (or a face-sharing inconsistency): release the farthest cell left
      while (this->InDegree[priority[oldest]] < 0)
      {
        ++oldest;
      }
      c = priority[oldest];
      ++cycles;
    }
    if (this->InDegree[c] < 0)
    {
      continue;
    }
    this->InDegree[c] = -1; // done
    order.push_back(c);
    for (int k = 0; k < 4; ++k)
    {
      if (this->Behind[c] & (1u << k))
      {
        const int32_t nb = neighbors[4 * c + k];
        if (this->InDegree[nb] > 0 && --this->InDegree[nb] == 0)
        {
          release(static_cast<uint32_t>(nb));
        }
      }
    }
  }
  return cycles;
}
}

namespace ppi
{
void OrderPieces(const std::vector<uint32_t>& order, const uint32_t* cellNodes, bool split,
  const std::vector<float>& nodes, const float* planes, const float* points,
  const uint32_t* tets, const double eye[3], const double direction[3], bool perspective,
  std::vector<uint32_t>& pieces)
{
  pieces.clear(); // keeps its capacity: no allocation once grown
  const auto add = [&pieces](uint32_t cell, uint32_t interval) {
    pieces.push_back(cell);
    pieces.push_back(interval);
  };
  for (const uint32_t c : order)
  {
    const uint32_t lo = cellNodes[2 * c], hi = cellNodes[2 * c + 1];
    if (!split || lo >= hi)
    {
      add(c, lo);
      continue;
    }
    // the cell's scalar at the eye (perspective) or its rate along the view
    double value = 0.0;
    for (int k = 0; k < 4; ++k)
    {
      const float* g = planes + 16 * c + 4 * k;
      const double s = points[4 * tets[4 * c + k] + 3];
      value += s * (perspective
          ? g[0] * eye[0] + g[1] * eye[1] + g[2] * eye[2] + g[3]
          : g[0] * direction[0] + g[1] * direction[1] + g[2] * direction[2]);
    }
    // the interval holding that value (parallel: above all when s grows along the view)
    uint32_t holding;
    if (perspective)
    {
      holding = static_cast<uint32_t>(
        std::upper_bound(nodes.begin(), nodes.end(), value) - nodes.begin());
    }
    else
    {
      holding = value > 0.0 ? 0 : static_cast<uint32_t>(nodes.size()) + 1;
    }
    for (uint32_t j = hi; j >= lo && j > holding; --j)
    {
      add(c, j | PieceClip);
    }
    for (uint32_t j = lo; j <= hi && j < holding; ++j)
    {
      add(c, j | PieceClip);
    }
    if (holding >= lo && holding <= hi)
    {
      add(c, holding | PieceClip);
    }
  }
}
}
