#include "ppiSort.h"
#include "ppiParallel.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <numeric>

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
  size_t words = this->Rank.capacity() + this->Heap.capacity() + this->InDegree.capacity() +
    this->Keys.capacity() + this->KeysTmp.capacity() + this->OrderTmp.capacity() +
    this->OrderTmp2.capacity() + this->Priority.capacity() + this->BoundarySlots.capacity() +
    this->BoundaryCorners.capacity() + sizeof(Flat) / 4 * this->Projected.capacity() +
    6 * this->BinFaces.capacity();
  for (const auto* v : { &this->Entry, &this->Exit, &this->BinStart, &this->Stamp, &this->Pairs,
         &this->AfterStart, &this->After, &this->SharedFaces, &this->CellFaces })
  {
    words += v->capacity();
  }
  return 4 * (words + this->Alternative.capacity()) + this->Behind.capacity() +
    this->NeighborFaces.capacity() + this->FaceSigns.capacity() + this->SharedSides.capacity() +
    this->BoundaryFolded.capacity() / 8;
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
    if (j - i == 2)
    {
      // the gradients of the two cells' barycentric coordinates across the
      // face point into each cell: the same way if both lie on one side
      const float* g0 = planes ? planes + 4 * faces[i].Slot : nullptr;
      const float* g1 = planes ? planes + 4 * faces[i + 1].Slot : nullptr;
      const bool folded = planes &&
        static_cast<double>(g0[0]) * g1[0] + static_cast<double>(g0[1]) * g1[1] +
            static_cast<double>(g0[2]) * g1[2] >
          0;
      const int32_t c0 = static_cast<int32_t>(faces[i].Slot / 4);
      const int32_t c1 = static_cast<int32_t>(faces[i + 1].Slot / 4);
      neighbors[faces[i].Slot] = folded ? -2 - c1 : c1;
      neighbors[faces[i + 1].Slot] = folded ? -2 - c0 : c0;
    }
    i = j;
  }
}

namespace
{
/// The cell across a face: the neighbour, also when folded over it; -1 for none.
int32_t Neighbor(int32_t code)
{
  return code < -1 ? -2 - code : code;
}

/// Which side of face k of a tetrahedron the view (eye, 1) or (-direction,
/// 0) is on, computed from the face's corners in increasing id order so that
/// both cells sharing the face get the same bits: n = (b - a) x (c - a), then
/// n . (a - eye) or n . direction. A cell's barycentric coordinate of the
/// eye across the face (beta_k(eye), or -grad beta_k . direction) has this
/// sign, times -1 where the cell's FaceSigns bit k is set.
double FaceSide(
  const float* points, size_t stride, const uint32_t* tet, int k, const double view[4])
{
  uint32_t v[3] = { tet[k == 0 ? 1 : 0], tet[k <= 1 ? 2 : 1], tet[k <= 2 ? 3 : 2] };
  if (v[0] > v[1])
  {
    std::swap(v[0], v[1]);
  }
  if (v[1] > v[2])
  {
    std::swap(v[1], v[2]);
  }
  if (v[0] > v[1])
  {
    std::swap(v[0], v[1]);
  }
  const float* a = points + stride * v[0];
  const float* b = points + stride * v[1];
  const float* c = points + stride * v[2];
  const double ab[3] = { double(b[0]) - a[0], double(b[1]) - a[1], double(b[2]) - a[2] };
  const double ac[3] = { double(c[0]) - a[0], double(c[1]) - a[1], double(c[2]) - a[2] };
  const double n[3] = { ab[1] * ac[2] - ab[2] * ac[1], ab[2] * ac[0] - ab[0] * ac[2],
    ab[0] * ac[1] - ab[1] * ac[0] };
  return n[0] * (view[3] * a[0] - view[0]) + n[1] * (view[3] * a[1] - view[1]) +
    n[2] * (view[3] * a[2] - view[2]);
}
}

void DepthSorter::SetFaceSigns(
  const float* points, const uint32_t* tets, const int32_t* neighbors, size_t n)
{
  // beta_k is 1 at corner k: FaceSide's sign with corner k for the eye (on
  // the faces with a cell across them: the others are never asked)
  this->FaceSigns.assign(n, 0);
  for (size_t c = 0; c < n; ++c)
  {
    for (int k = 0; k < 4; ++k)
    {
      if (neighbors[4 * c + k] == -1)
      {
        continue;
      }
      const float* p = points + this->Stride * tets[4 * c + k];
      const double corner[4] = { p[0], p[1], p[2], 1.0 };
      const bool negative = FaceSide(points, this->Stride, tets + 4 * c, k, corner) < 0;
      this->FaceSigns[c] |= negative ? static_cast<uint8_t>(1u << k) : 0;
    }
  }
  // across a face link (not folded) the two cells lie on its two sides
  this->FaceSignsOpposite = true;
  for (size_t slot = 0; slot < 4 * n && this->FaceSignsOpposite; ++slot)
  {
    const int32_t nb = neighbors[slot];
    for (int j = 0; nb >= 0 && j < 4; ++j)
    {
      if (neighbors[4 * static_cast<size_t>(nb) + j] == static_cast<int32_t>(slot / 4))
      {
        this->FaceSignsOpposite =
          ((this->FaceSigns[slot / 4] >> (slot % 4)) & 1) != ((this->FaceSigns[nb] >> j) & 1);
      }
    }
  }
}

size_t DepthSorter::SortTopological(const float* points, const uint32_t* tets, const float* planes,
  const int32_t* neighbors, const float* centroids, const double* spheres, size_t n,
  const double eye[3], const double direction[3], bool perspective, std::vector<uint32_t>& order)
{
  std::vector<uint32_t>& priority = this->Priority;
  // a convex mesh without folded cells: adjacency alone orders it, any order
  // of the free cells will do, and no priority is needed but for cycles
  const bool folded = this->Folded && this->MeshCells == n;
  const bool plain = this->MeshCells == n && this->BoundaryCells == 0 && !folded;
  if (this->Delaunay && this->MeshCells == n && this->BoundaryCells == n)
  {
    this->SortPower(spheres, centroids, n, eye, direction, perspective, priority);
  }
  else if (!plain)
  {
    this->Sort(centroids, n, eye, direction, perspective, priority);
  }
  this->Rank.resize(plain ? 0 : n);
  for (size_t r = 0; !plain && r < n; ++r)
  {
    this->Rank[priority[r]] = static_cast<uint32_t>(r);
  }
  if (this->MeshCells != n && this->FaceSigns.size() != n)
  {
    this->SetFaceSigns(points, tets, neighbors, n); // SetMesh was not called for this mesh
  }
  // the order with the folded links' faces as boundary faces (their pairs
  // soft); where that breaks cycles, also without them, and the one that
  // breaks fewer (the crushed can's interpenetrating walls: 444 against 144)
  const auto attempt = [&](bool foldedFaces) -> size_t
  {
    // edges: cell -> the neighbours in front of it (the eye is outside their
    // shared face); soft ones between cells folded over each other, the first
    // to give way in a cycle. Each cell decides its own faces (Behind) and,
    // since both cells of a face link compute the same FaceSide, counts the
    // neighbours that have it in front (InDegree: the cells it waits for) in the
    // same pass, split across threads, each writing only its own cells. Folded
    // links are decided by each cell (FoldedFront): their counts take a second
    // pass that reads the neighbours' decisions.
    this->InDegree.resize(n);
    this->Behind.resize(n);
    if (folded)
    {
      this->FoldedConfidence.resize(this->FoldedSlots.size());
    }
    // the view: (eye, 1), or (-direction, 0) for a parallel projection
    const double e[4] = { perspective ? eye[0] : -direction[0],
      perspective ? eye[1] : -direction[1], perspective ? eye[2] : -direction[2],
      perspective ? 1.0 : 0.0 };
    uint8_t* behindOut = this->Behind.data();
    int32_t* waitsOut = this->InDegree.data();
    const uint8_t* faceOf = this->MeshCells == n ? this->NeighborFaces.data() : nullptr;
    const uint8_t* signs = this->FaceSigns.data();
    const size_t stride = this->Stride;
    const bool onePass = !folded && this->FaceSignsOpposite;
    // a face with a cell across it that orders the two: not the boundary, nor a
    // folded link SetMesh has not seen
    const auto linked = [folded](int32_t code) { return code >= 0 || (code < -1 && folded); };
    if (onePass && this->MeshCells == n && this->CellFaces.size() == 4 * n)
    {
      // each shared face's side once, then each cell reads its faces' (a pass
      // of its own: the general one below, reading the sides through a lambda
      // or a flag, measured 10-15 % slower in BenchSort, alternated)
      const size_t faces = this->SharedFaces.size();
      this->SharedSides.resize(faces);
      int8_t* sides = this->SharedSides.data();
      const uint32_t* shared = this->SharedFaces.data();
      ParallelFor(faces, 65536,
        [=](size_t, size_t begin, size_t end)
        {
          for (size_t f = begin; f < end; ++f)
          {
            const uint32_t slot = shared[f];
            const double side = FaceSide(points, stride, tets + 4 * (slot / 4), slot % 4, e);
            sides[f] = static_cast<int8_t>((side > 0) - (side < 0));
          }
        });
      const uint32_t* cellFaces = this->CellFaces.data();
      ParallelFor(n, 32768,
        [=](size_t, size_t begin, size_t end)
        {
          for (size_t c = begin; c < end; ++c)
          {
            uint8_t behind = 0;
            int32_t waits = 0;
            for (int k = 0; k < 4; ++k)
            {
              if (neighbors[4 * c + k] < 0)
              {
                continue;
              }
              const int side =
                (signs[c] >> k) & 1 ? -sides[cellFaces[4 * c + k]] : sides[cellFaces[4 * c + k]];
              waits += side > 0;
              behind |= side < 0 ? static_cast<uint8_t>(1u << k) : 0;
            }
            behindOut[c] = behind;
            waitsOut[c] = waits;
          }
        });
    }
    else
    {
      ParallelFor(n, 32768,
        [=](size_t, size_t begin, size_t end)
        {
          for (size_t c = begin; c < end; ++c)
          {
            uint8_t behind = 0;
            int32_t waits = 0;
            for (int k = 0; k < 4; ++k)
            {
              const int32_t code = neighbors[4 * c + k], nb = Neighbor(code);
              if (!linked(code))
              {
                continue;
              }
              // across a face, the neighbour is in front where the eye is on its
              // side, and waits where the eye is on this cell's side; folded over
              // each other (the face says nothing), as the reference composites
              // them on the ray through the face's centroid (FoldedFront)
              double side = FaceSide(points, stride, tets + 4 * c, k, e);
              side = (signs[c] >> k) & 1 ? -side : side;
              bool front = side < 0;
              waits += side > 0;
              if (code < -1)
              {
                float sure = 0;
                front = this->FoldedFront(planes, neighbors, c, k, static_cast<uint32_t>(nb), eye,
                  direction, perspective, side, &sure);
                this->FoldedConfidence[this->FoldedIndex(4 * c + k)] = sure;
              }
              behind |= front ? static_cast<uint8_t>(1u << k) : 0;
            }
            behindOut[c] = behind;
            if (onePass)
            {
              waitsOut[c] = waits;
            }
          }
        });
    }
    if (!onePass)
    {
      ParallelFor(n, 32768,
        [=](size_t, size_t begin, size_t end)
        {
          for (size_t c = begin; c < end; ++c)
          {
            int32_t waits = 0;
            for (int k = 0; k < 4; ++k)
            {
              const int32_t code = neighbors[4 * c + k], nb = Neighbor(code);
              if (!linked(code))
              {
                continue;
              }
              int j = faceOf ? faceOf[4 * c + k] : 0;
              while (!faceOf && j < 3 && Neighbor(neighbors[4 * nb + j]) != static_cast<int32_t>(c))
              {
                ++j;
              }
              waits += (behindOut[nb] >> j) & 1; // nb has c in front: c waits for it
            }
            waitsOut[c] = waits;
          }
        });
    }
    if (plain)
    {
      return this->SortPlain(neighbors, centroids, n, eye, direction, perspective, order);
    }
    // boundary faces rays leave through before those behind them they re-enter through
    const bool pairs = this->BoundaryCells == n && n > 0 &&
      this->BoundaryPairs(planes, n, eye, direction, perspective, foldedFaces);
    this->PairsGivenUp = this->BoundaryCells == n && n > 0 && !pairs;
    // Kahn's algorithm, the free cell first in priority order first. Free cells
    // ahead of the scan position are only flagged (the scan finds them); a heap
    // holds just those freed behind it. When the priority order is nearly
    // consistent with adjacency (the centroid order on well-shaped meshes), the
    // heap stays almost empty and the pass is linear.
    order.clear();
    order.reserve(n);
    this->Heap.clear();
    this->BeforeStart.clear(); // DropFoldedEdge's, made for this frame's pairs if needed
    auto later = [this](uint32_t a, uint32_t b) { return this->Rank[a] > this->Rank[b]; };
    size_t scan = 0;   // priority position: every free cell ahead of it is flagged free
    size_t oldest = 0; // priority position of the first cell not yet output
    size_t cycles = 0;
    auto release = [&](uint32_t c)
    {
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
        // stuck: every cell left waits on another, so the edges make a cycle.
        // One of folded cells gives way where it has one (their order is the
        // reference's on some rays only anyway: DropFoldedEdge); otherwise (a
        // cycle of face links and boundary pairs, or a face-sharing
        // inconsistency) the farthest cell left goes, and the cycle is counted
        while (this->InDegree[priority[oldest]] < 0)
        {
          ++oldest;
        }
        uint32_t farthest = priority[oldest];
        if (this->DropFoldedEdge(neighbors, pairs, priority[oldest], n, farthest))
        {
          continue; // the edge's cell may be free now: found by the scan or the heap
        }
        c = farthest;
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
          const int32_t nb = Neighbor(neighbors[4 * c + k]);
          if (this->InDegree[nb] > 0 && --this->InDegree[nb] == 0)
          {
            release(static_cast<uint32_t>(nb));
          }
        }
      }
      for (uint32_t e = pairs ? this->AfterStart[c] : 0; pairs && e < this->AfterStart[c + 1]; ++e)
      {
        if (this->After[e] == DroppedPair)
        {
          continue;
        }
        const uint32_t a = this->After[e] & ~SoftPair;
        if (this->InDegree[a] > 0 && --this->InDegree[a] == 0)
        {
          release(a);
        }
      }
    }
    return cycles;
  };
  this->PairsGivenUp = false;
  size_t cycles = attempt(true);
  if (folded && cycles > 0 && this->BoundaryCells == n) // folded faces are boundary faces
  {
    this->Alternative.swap(order);
    const bool givenUp = this->PairsGivenUp;
    const size_t without = attempt(false);
    if (without < cycles)
    {
      cycles = without;
    }
    else
    {
      order.swap(this->Alternative);
      this->PairsGivenUp = givenUp;
    }
  }
  return cycles;
}

size_t DepthSorter::SortPlain(const int32_t* neighbors, const float* centroids, size_t n,
  const double eye[3], const double direction[3], bool perspective, std::vector<uint32_t>& order)
{
  // Kahn's algorithm with the order itself as the queue: a cell joins it once
  // every cell behind it has (and is marked done, -1)
  order.clear();
  order.reserve(n);
  for (size_t c = 0; c < n; ++c)
  {
    if (this->InDegree[c] == 0)
    {
      this->InDegree[c] = -1;
      order.push_back(static_cast<uint32_t>(c));
    }
  }
  size_t cycles = 0, oldest = 0;
  bool ranked = false;
  for (size_t head = 0; head < n; ++head)
  {
    if (head == order.size())
    {
      // a cycle: the farthest cell left (by centroid) goes
      if (!ranked)
      {
        this->Sort(centroids, n, eye, direction, perspective, this->Priority);
        ranked = true;
      }
      while (this->InDegree[this->Priority[oldest]] < 0)
      {
        ++oldest;
      }
      this->InDegree[this->Priority[oldest]] = -1;
      order.push_back(this->Priority[oldest]);
      ++cycles;
    }
    // the queue ahead is known: fetch what its cells will read (their
    // neighbours and faces 32 ahead, the neighbours' counts 16 ahead: in
    // BenchSort the best of 16/8, 32/16 and 64/32)
    if (head + 32 < order.size())
    {
      const uint32_t ahead = order[head + 32];
      __builtin_prefetch(neighbors + 4 * ahead);
      __builtin_prefetch(this->Behind.data() + ahead);
    }
    if (head + 16 < order.size())
    {
      const uint32_t ahead = order[head + 16];
      for (int k = 0; k < 4; ++k)
      {
        const int32_t nb = neighbors[4 * ahead + k];
        if (nb >= 0)
        {
          __builtin_prefetch(this->InDegree.data() + nb, 1);
        }
      }
    }
    const uint32_t c = order[head];
    for (int k = 0; k < 4; ++k)
    {
      if (this->Behind[c] & (1u << k))
      {
        const int32_t nb = neighbors[4 * c + k];
        if (this->InDegree[nb] > 0 && --this->InDegree[nb] == 0)
        {
          this->InDegree[nb] = -1;
          order.push_back(static_cast<uint32_t>(nb));
        }
      }
    }
  }
  return cycles;
}

bool DepthSorter::DropFoldedEdge(
  const int32_t* neighbors, bool pairs, uint32_t start, size_t n, uint32_t& farthest)
{
  // the cells drawn before each (boundary pairs reversed), built once a frame
  if (pairs && this->BeforeStart.empty())
  {
    this->BeforeStart.assign(n + 1, 0);
    for (uint32_t e = 0; e < this->After.size(); ++e)
    {
      ++this->BeforeStart[(this->After[e] & ~SoftPair) + 1];
    }
    std::partial_sum(this->BeforeStart.begin(), this->BeforeStart.end(), this->BeforeStart.begin());
    this->Before.resize(this->After.size());
    this->Cursor.assign(this->BeforeStart.begin(), this->BeforeStart.end() - 1);
    for (size_t b = 0; b < n; ++b)
    {
      for (uint32_t e = this->AfterStart[b]; e < this->AfterStart[b + 1]; ++e)
      {
        this->Before[this->Cursor[this->After[e] & ~SoftPair]++] = static_cast<uint32_t>(b);
      }
    }
  }
  // walk back from start along edges from cells not yet drawn until a cell
  // comes round again: the cycle; each step (cell, face of the cell before it
  // or -1 for a pair)
  ++this->Walk;
  if (this->Walked.size() != n)
  {
    this->Walked.assign(n, 0);
  }
  this->Path.clear();
  uint32_t c = start;
  while (this->Walked[c] != this->Walk)
  {
    this->Walked[c] = this->Walk;
    int32_t from = -1, face = -1;
    // the edges that may give way first (folded neighbours, then pairs
    // through folded faces), then face links, then the other pairs: a cycle
    // through a soft edge has one to drop
    const auto pairFrom = [&](bool soft)
    {
      for (uint32_t e = pairs ? this->BeforeStart[c] : 0;
           from < 0 && pairs && e < this->BeforeStart[c + 1]; ++e)
      {
        const uint32_t b = this->Before[e];
        const size_t edge = this->InDegree[b] >= 0 ? this->PairEdge(b, c) : SIZE_MAX;
        if (edge < this->After.size() && ((this->After[edge] & SoftPair) != 0) == soft)
        {
          from = static_cast<int32_t>(b);
        }
      }
    };
    for (int pass = 0; pass < 2 && from < 0; ++pass)
    {
      for (int k = 0; k < 4 && from < 0; ++k)
      {
        const int32_t nb = Neighbor(neighbors[4 * c + k]);
        if (nb < 0 || this->InDegree[nb] < 0 || (pass == 0) != (neighbors[4 * c + k] < -1))
        {
          continue;
        }
        for (int j = 0; j < 4; ++j)
        {
          if ((this->Behind[nb] & (1u << j)) &&
            Neighbor(neighbors[4 * nb + j]) == static_cast<int32_t>(c))
          {
            from = nb;
            face = j;
          }
        }
      }
      if (pass == 0)
      {
        pairFrom(true);
      }
    }
    pairFrom(false);
    if (from < 0)
    {
      return false; // an inconsistency: the counts say otherwise (farthest: start)
    }
    this->Path.push_back({ static_cast<uint32_t>(from), face, c });
    c = static_cast<uint32_t>(from);
  }
  // a cell the dropped edge frees: the scan has passed every cell, so the heap must hold it
  const auto release = [this](uint32_t cell)
  {
    if (--this->InDegree[cell] == 0)
    {
      this->Heap.push_back(cell);
      std::push_heap(this->Heap.begin(), this->Heap.end(),
        [this](uint32_t a, uint32_t b) { return this->Rank[a] > this->Rank[b]; });
    }
  };
  // the cycle is the path from c's first visit on; drop its folded edge whose
  // order was the least sure (FoldedFront), if it has one
  bool inCycle = false;
  const Step* weakest = nullptr;
  float least = 0;
  for (const Step& step : this->Path)
  {
    inCycle = inCycle || step.To == c;
    if (inCycle && this->Rank[step.To] < this->Rank[farthest])
    {
      farthest = step.To;
    }
    if (inCycle && step.Face >= 0 && neighbors[4 * step.From + step.Face] < -1)
    {
      const float sure = this->FoldedConfidence[this->FoldedIndex(4 * step.From + step.Face)];
      if (!weakest || sure < least)
      {
        weakest = &step;
        least = sure;
      }
    }
  }
  if (!weakest)
  {
    // no folded link in it: a boundary pair through a folded face gives way
    // if it has one (those faces bound the mesh only where nothing overlaps
    // the cells across them)
    inCycle = false;
    for (const Step& step : this->Path)
    {
      inCycle = inCycle || step.To == c;
      const size_t e = inCycle && step.Face < 0 ? this->PairEdge(step.From, step.To) : SIZE_MAX;
      if (e < this->After.size() && (this->After[e] & SoftPair))
      {
        this->After[e] = DroppedPair;
        release(step.To);
        return true;
      }
    }
    return false;
  }
  this->Behind[weakest->From] &= static_cast<uint8_t>(~(1u << weakest->Face));
  release(weakest->To);
  return true;
}

size_t DepthSorter::PairEdge(uint32_t b, uint32_t a) const
{
  for (uint32_t e = this->AfterStart[b]; e < this->AfterStart[b + 1]; ++e)
  {
    if (this->After[e] != DroppedPair && (this->After[e] & ~SoftPair) == a)
    {
      return e;
    }
  }
  return SIZE_MAX;
}

size_t DepthSorter::FoldedIndex(size_t slot) const
{
  return static_cast<size_t>(
    std::lower_bound(this->FoldedSlots.begin(), this->FoldedSlots.end(), slot) -
    this->FoldedSlots.begin());
}

bool DepthSorter::FoldedFront(const float* planes, const int32_t* neighbors, size_t c, int k,
  uint32_t m, const double eye[3], const double direction[3], bool perspective, double side,
  float* sure) const
{
  // the ray through the shared face's centroid p, into the cells' side of it
  const size_t index = this->FoldedIndex(4 * c + k);
  const double* p = this->FoldedCentroids.data() + 3 * index;
  double d[3];
  for (int a = 0; a < 3; ++a)
  {
    d[a] = perspective ? p[a] - eye[a] : direction[a];
  }
  const float* gk = planes + 16 * c + 4 * k;
  const double into = gk[0] * d[0] + gk[1] * d[1] + gk[2] * d[2] > 0 ? 1.0 : -1.0;
  // how far it runs in a cell from p, entered (or left) through face f there
  auto length = [&](size_t cell, int f)
  {
    double t = std::numeric_limits<double>::infinity();
    for (int j = 0; j < 4; ++j)
    {
      const float* g = planes + 16 * cell + 4 * j;
      const double rate = into * (g[0] * d[0] + g[1] * d[1] + g[2] * d[2]);
      const double at = g[0] * p[0] + g[1] * p[1] + g[2] * p[2] + g[3];
      if (j != f && rate < 0)
      {
        t = std::min(t, std::max(at, 0.0) / -rate);
      }
    }
    return t;
  };
  int j = 0;
  while (j < 3 && Neighbor(neighbors[4 * m + j]) != static_cast<int32_t>(c))
  {
    ++j;
  }
  const double own = length(c, k), other = length(m, j);
  // the reference composites by midpoint: along this ray both segments end at
  // p, so the shorter one is nearer the face; nearer the eye where the face
  // looks at it (side < 0: rays enter both through it), farther otherwise
  const bool shorter = other != own ? other < own : m < c;
  *sure = static_cast<float>(
    std::abs(other - own) / std::max({ other, own, std::numeric_limits<double>::min() }));
  return (side < 0) == shorter;
}
}

namespace ppi
{
namespace
{
// The candidate face pairs per cell (binned together on the screen) beyond
// which a frame gives the boundary pairs up: the folded S shell has 25, the
// Blunt Fin 5, a Delaunay mesh with 70% of its cells removed at random 1300.
constexpr size_t PairBudget = 64;

using Vec = std::array<double, 3>;
Vec Sub(const Vec& a, const Vec& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
double Dot(const Vec& a, const Vec& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
Vec Cross(const Vec& a, const Vec& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}
Vec Corner(const float* corners, int j)
{
  return { corners[3 * j], corners[3 * j + 1], corners[3 * j + 2] };
}

uint32_t Root(std::vector<uint32_t>& parent, uint32_t i)
{
  while (parent[i] != i)
  {
    i = parent[i] = parent[parent[i]];
  }
  return i;
}

// Where the corners of a face lie from the plane beta(x) = h.x + h[3] = 0 of
// another: 1 all on its far side from the eye (or on it), -1 all on the eye's
// side, 0 on both. eye: the sign of beta on the eye's side. Within a few
// float roundings of the plane counts as on it.
int Sides(const float* h, double eye, const float* corners)
{
  bool far = true, near = true;
  for (int j = 0; j < 3; ++j)
  {
    const float* x = corners + 3 * j;
    const double terms[4] = { h[0] * static_cast<double>(x[0]), h[1] * static_cast<double>(x[1]),
      h[2] * static_cast<double>(x[2]), h[3] };
    const double beta = eye * (terms[0] + terms[1] + terms[2] + terms[3]);
    const double tolerance =
      4e-7 * (std::abs(terms[0]) + std::abs(terms[1]) + std::abs(terms[2]) + std::abs(terms[3]));
    far = far && beta <= tolerance;
    near = near && beta >= -tolerance;
  }
  return far ? 1 : near ? -1 : 0;
}
}

// The part of convex polygon b inside convex polygon a: returns its area and
// a point inside it (the mean of its corners). Each of a's edges adds a corner
// at most: 8 from two quadrilaterals.
double DepthSorter::Overlap(const Flat& a, const Flat& b, double point[2])
{
  double poly[2][16], *in = poly[0], *out = poly[1];
  int count = b.Count;
  std::copy(b.XY, b.XY + 2 * b.Count, in);
  double turn = 0; // twice a's signed area: its corners' sense
  for (int e = 0; e < a.Count; ++e)
  {
    const double* p = a.XY + 2 * e;
    const double* q = a.XY + 2 * ((e + 1) % a.Count);
    turn += p[0] * q[1] - p[1] * q[0];
  }
  for (int e = 0; e < a.Count && count > 0; ++e)
  {
    const double* p = a.XY + 2 * e;
    const double* q = a.XY + 2 * ((e + 1) % a.Count);
    auto inside = [&](const double* v)
    { return ((q[0] - p[0]) * (v[1] - p[1]) - (q[1] - p[1]) * (v[0] - p[0])) * turn; };
    int m = 0;
    for (int i = 0; i < count; ++i)
    {
      const double* u = in + 2 * i;
      const double* v = in + 2 * ((i + 1) % count);
      const double su = inside(u), sv = inside(v);
      if (su >= 0)
      {
        out[2 * m] = u[0];
        out[2 * m + 1] = u[1];
        ++m;
      }
      if ((su >= 0) != (sv >= 0))
      {
        const double t = su / (su - sv);
        out[2 * m] = u[0] + t * (v[0] - u[0]);
        out[2 * m + 1] = u[1] + t * (v[1] - u[1]);
        ++m;
      }
    }
    count = m;
    std::swap(in, out);
  }
  double area = 0;
  point[0] = point[1] = 0;
  for (int i = 0; i < count; ++i)
  {
    const double* u = in + 2 * i;
    const double* v = in + 2 * ((i + 1) % count);
    area += u[0] * v[1] - u[1] * v[0];
    point[0] += u[0] / count;
    point[1] += u[1] / count;
  }
  return 0.5 * std::abs(area);
}

double DepthSorter::Area(const Flat& a)
{
  double twice = 0;
  for (int e = 0; e < a.Count; ++e)
  {
    const double* p = a.XY + 2 * e;
    const double* q = a.XY + 2 * ((e + 1) % a.Count);
    twice += p[0] * q[1] - p[1] * q[0];
  }
  return 0.5 * std::abs(twice);
}

// Whether convex polygons a and b overlap in more than an edge or a corner:
// no edge of either separates them (separating axes).
bool DepthSorter::Overlaps(const Flat& a, const Flat& b)
{
  for (int t = 0; t < 2; ++t)
  {
    const Flat& p = t ? b : a;
    const Flat& other = t ? a : b;
    for (int e = 0; e < p.Count; ++e)
    {
      const double* u = p.XY + 2 * e;
      const double* v = p.XY + 2 * ((e + 1) % p.Count);
      const double* w = p.XY + 2 * ((e + 2) % p.Count);
      const double nx = u[1] - v[1], ny = v[0] - u[0];
      const double own = nx * (w[0] - u[0]) + ny * (w[1] - u[1]);
      const double eps = 1e-10 * (nx * nx + ny * ny) * std::abs(own);
      bool apart = true;
      for (int j = 0; j < other.Count && apart; ++j)
      {
        apart = (nx * (other.XY[2 * j] - u[0]) + ny * (other.XY[2 * j + 1] - u[1])) * own <= eps;
      }
      if (apart)
      {
        return false;
      }
    }
  }
  return true;
}

void DepthSorter::SetMesh(const float* points, size_t stride, const uint32_t* tets,
  const double* spheres, const int32_t* neighbors, size_t n)
{
  // Delaunay: across each face link, the far corner outside the cell's circumsphere
  this->MeshCells = n;
  this->Stride = stride;
  this->SetFaceSigns(points, tets, neighbors, n);
  this->Delaunay = true;
  // folded links: each slot (4 * cell + face) with its face's centroid
  this->FoldedSlots.clear();
  this->FoldedCentroids.clear();
  for (size_t slot = 0; slot < 4 * n; ++slot)
  {
    if (neighbors[slot] < -1)
    {
      this->FoldedSlots.push_back(static_cast<uint32_t>(slot));
      const size_t c = slot / 4;
      for (int a = 0; a < 3; ++a)
      {
        double sum = 0;
        for (int j = 0; j < 4; ++j)
        {
          sum += j != static_cast<int>(slot % 4) ? points[stride * tets[4 * c + j] + a] : 0.0;
        }
        this->FoldedCentroids.push_back(sum / 3);
      }
    }
  }
  this->Folded = !this->FoldedSlots.empty();
  // each face's index in the neighbour across it
  this->NeighborFaces.assign(4 * n, 0);
  for (size_t slot = 0; slot < 4 * n; ++slot)
  {
    const int32_t nb = Neighbor(neighbors[slot]);
    for (uint8_t j = 0; nb >= 0 && j < 4; ++j)
    {
      if (Neighbor(neighbors[4 * static_cast<size_t>(nb) + j]) == static_cast<int32_t>(slot / 4))
      {
        this->NeighborFaces[slot] = j;
      }
    }
  }
  // (only where the frame's pass can use them: no folded links, one cell on each side)
  const bool shared = !this->Folded && this->FaceSignsOpposite;
  this->SharedFaces.clear();
  this->CellFaces.assign(shared ? 4 * n : 0, 0);
  const auto first = [neighbors](size_t slot) // the face's first slot: the lower cell's
  { return neighbors[slot] >= 0 && static_cast<size_t>(neighbors[slot]) > slot / 4; };
  size_t faces = 0;
  for (size_t slot = 0; shared && slot < 4 * n; ++slot)
  {
    faces += first(slot);
  }
  this->SharedFaces.reserve(faces);
  for (size_t slot = 0; shared && slot < 4 * n; ++slot)
  {
    if (first(slot))
    {
      const uint32_t f = static_cast<uint32_t>(this->SharedFaces.size());
      this->SharedFaces.push_back(static_cast<uint32_t>(slot));
      this->CellFaces[slot] = f;
      this->CellFaces[4 * static_cast<size_t>(neighbors[slot]) + this->NeighborFaces[slot]] = f;
    }
  }
  this->FoldedConfidence.assign(this->FoldedSlots.size(), 0.0f);
  for (size_t c = 0; c < n && this->Delaunay; ++c)
  {
    for (int k = 0; k < 4 && this->Delaunay; ++k)
    {
      const int32_t nb = neighbors[4 * c + k];
      this->Delaunay = nb > -2; // not an inverted cell
      if (nb < 0 || static_cast<size_t>(nb) < c)
      {
        continue;
      }
      uint32_t far = tets[4 * nb];
      for (int j = 0; j < 4; ++j)
      {
        const uint32_t v = tets[4 * nb + j];
        if (v != tets[4 * c + (k + 1) % 4] && v != tets[4 * c + (k + 2) % 4] &&
          v != tets[4 * c + (k + 3) % 4])
        {
          far = v;
        }
      }
      const float* q = points + stride * far;
      const double* sphere = spheres + 4 * c;
      const Vec x = { q[0], q[1], q[2] }, centre = { sphere[0], sphere[1], sphere[2] };
      const double power = Dot(x, x) - 2 * Dot(x, centre) + sphere[3]; // |x - c|^2 - r^2
      this->Delaunay = power >= -1e-5 * (Dot(centre, centre) - sphere[3]);
    }
  }
  this->BoundarySlots.clear();
  this->BoundaryCorners.clear();
  this->BoundaryFolded.clear();
  // edges of the boundary faces: (smaller id, larger id, face, opposite corner).
  // A folded link's face is a boundary face of both its cells: they lie on
  // one side of it, nothing is attached to the other, so rays leave (or
  // enter) both through it, as through the mesh's boundary
  std::vector<std::array<uint32_t, 4>> edges;
  for (size_t c = 0; c < n; ++c)
  {
    for (int k = 0; k < 4; ++k)
    {
      if (neighbors[4 * c + k] >= 0)
      {
        continue;
      }
      const uint32_t face = static_cast<uint32_t>(this->BoundarySlots.size());
      this->BoundarySlots.push_back(static_cast<uint32_t>(4 * c + k));
      this->BoundaryFolded.push_back(neighbors[4 * c + k] < -1);
      uint32_t ids[3];
      for (int j = 0, m = 0; j < 4; ++j)
      {
        if (j != k)
        {
          ids[m++] = tets[4 * c + j];
        }
      }
      for (int j = 0; j < 3; ++j)
      {
        const float* p = points + stride * ids[j];
        this->BoundaryCorners.insert(this->BoundaryCorners.end(), p, p + 3);
        const uint32_t a = ids[j], b = ids[(j + 1) % 3];
        edges.push_back({ std::min(a, b), std::max(a, b), face, ids[(j + 2) % 3] });
      }
    }
  }
  // convex: one closed surface (every edge on two faces, all connected), and
  // at each edge each face's far corner on the inner side of the other face
  std::sort(edges.begin(), edges.end());
  std::vector<uint32_t> parent(this->BoundarySlots.size());
  std::iota(parent.begin(), parent.end(), 0u);
  bool convex = !edges.empty() && !this->Folded;
  for (size_t i = 0; i < edges.size() && convex; i += 2)
  {
    const auto& e0 = edges[i];
    if (i + 1 >= edges.size() || edges[i + 1][0] != e0[0] || edges[i + 1][1] != e0[1] ||
      (i + 2 < edges.size() && edges[i + 2][0] == e0[0] && edges[i + 2][1] == e0[1]))
    {
      convex = false; // an open or non-manifold boundary
      break;
    }
    const auto& e1 = edges[i + 1];
    parent[Root(parent, e0[2])] = Root(parent, e1[2]);
    for (int side = 0; side < 2 && convex; ++side)
    {
      const auto& e = side ? e1 : e0;
      const auto& other = side ? e0 : e1;
      const uint32_t slot = this->BoundarySlots[e[2]];
      const Vec a = Corner(this->BoundaryCorners.data() + 9 * e[2], 0);
      const Vec normal = Cross(Sub(Corner(this->BoundaryCorners.data() + 9 * e[2], 1), a),
        Sub(Corner(this->BoundaryCorners.data() + 9 * e[2], 2), a));
      const float* o = points + stride * tets[slot]; // the cell's corner opposite the face
      const float* q = points + stride * other[3];
      const Vec toCell = Sub({ o[0], o[1], o[2] }, a), toFar = Sub({ q[0], q[1], q[2] }, a);
      const double inward = Dot(normal, toCell) > 0 ? 1.0 : -1.0;
      // the far corner more than 1e-5 (radians, about) outside: concave here
      convex =
        inward * Dot(normal, toFar) >= -1e-5 * std::sqrt(Dot(normal, normal) * Dot(toFar, toFar));
    }
  }
  for (uint32_t f = 0; f < parent.size() && convex; ++f)
  {
    convex = Root(parent, f) == Root(parent, 0);
  }
  this->BoundaryCells = convex ? 0 : n;
  if (convex)
  {
    this->BoundarySlots.clear();
    this->BoundaryCorners.clear();
    this->BoundaryFolded.clear();
  }
  this->BoundarySlots.shrink_to_fit();
  this->BoundaryCorners.shrink_to_fit();
}

bool DepthSorter::BoundaryPairs(const float* planes, size_t n, const double eye[3],
  const double direction[3], bool perspective, bool foldedFaces)
{
  // screen axes U, V across the direction of view D; depth z along D
  const double dn = std::sqrt(
    direction[0] * direction[0] + direction[1] * direction[1] + direction[2] * direction[2]);
  const Vec D = { direction[0] / dn, direction[1] / dn, direction[2] / dn };
  Vec axis = { 0, 0, 0 };
  axis[std::abs(D[0]) < std::abs(D[1]) ? (std::abs(D[0]) < std::abs(D[2]) ? 0 : 2)
                                       : (std::abs(D[1]) < std::abs(D[2]) ? 1 : 2)] = 1;
  Vec U = Cross(D, axis);
  const double un = std::sqrt(Dot(U, U));
  U = { U[0] / un, U[1] / un, U[2] / un };
  const Vec V = Cross(D, U);
  const Vec E = perspective ? Vec{ eye[0], eye[1], eye[2] } : Vec{ 0, 0, 0 };
  // each boundary face on the screen (perspective: its part in front of the
  // eye); rays enter its cell through it or leave through it
  const size_t nf = this->BoundarySlots.size();
  this->Projected.resize(nf);
  this->Entry.clear();
  this->Exit.clear();
  double lo[2] = { 1e300, 1e300 }, hi[2] = { -1e300, -1e300 };
  bool whole = false; // an entry face in front of the eye, not clipped
  for (uint32_t f = 0; f < nf; ++f)
  {
    if (!foldedFaces && this->BoundaryFolded[f])
    {
      continue; // neither an entry nor an exit face this time
    }
    const float* g = planes + 4 * this->BoundarySlots[f];
    const double side = perspective
      ? g[0] * eye[0] + g[1] * eye[1] + g[2] * eye[2] + g[3]
      : -(g[0] * direction[0] + g[1] * direction[1] + g[2] * direction[2]);
    Flat& r = this->Projected[f];
    Vec p[3];
    double z[3];
    for (int j = 0; j < 3; ++j)
    {
      p[j] = Sub(Corner(this->BoundaryCorners.data() + 9 * f, j), E);
      z[j] = Dot(p[j], D);
    }
    r.Near = std::min({ z[0], z[1], z[2] });
    r.Far = std::max({ z[0], z[1], z[2] });
    const double front = perspective ? 1e-6 * r.Far : -1e300; // nearer: behind the eye
    r.Count = 0;
    for (int j = 0; j < 3 && r.Far > front; ++j)
    {
      const int k = (j + 1) % 3;
      Vec kept[2];
      int m = 0;
      if (z[j] > front)
      {
        kept[m++] = p[j];
      }
      if ((z[j] > front) != (z[k] > front))
      {
        const double t = (front - z[j]) / (z[k] - z[j]);
        kept[m++] = { p[j][0] + t * (p[k][0] - p[j][0]), p[j][1] + t * (p[k][1] - p[j][1]),
          p[j][2] + t * (p[k][2] - p[j][2]) };
      }
      for (int i = 0; i < m; ++i)
      {
        const double w = perspective ? Dot(kept[i], D) : 1.0;
        double* xy = r.XY + 2 * r.Count++;
        xy[0] = Dot(kept[i], U) / w;
        xy[1] = Dot(kept[i], V) / w;
        for (int a = 0; a < 2; ++a)
        {
          r.Box[a] = r.Count > 1 ? std::min(r.Box[a], xy[a]) : xy[a];
          r.Box[2 + a] = r.Count > 1 ? std::max(r.Box[2 + a], xy[a]) : xy[a];
        }
      }
    }
    if (r.Count < 3 || side == 0)
    {
      continue; // behind the eye, or edge on
    }
    (side < 0 ? this->Entry : this->Exit).push_back(f);
    const bool clipped = r.Near <= front;
    if (side < 0 && !(clipped && whole))
    {
      // the bins span the entry faces, or those the eye's plane does not clip if any
      if (!clipped && !whole)
      {
        lo[0] = lo[1] = 1e300;
        hi[0] = hi[1] = -1e300;
        whole = true;
      }
      for (int a = 0; a < 2; ++a)
      {
        lo[a] = std::min(lo[a], r.Box[a]);
        hi[a] = std::max(hi[a], r.Box[2 + a]);
      }
    }
  }
  // the entry faces in a grid of bins over the screen, bins about their size
  const size_t ne = this->Entry.size();
  double mean[2] = { 0, 0 };
  for (const uint32_t f : this->Entry)
  {
    for (int a = 0; a < 2; ++a)
    {
      const double* box = this->Projected[f].Box;
      mean[a] += std::min(box[2 + a] - box[a], hi[a] - lo[a]) / ne;
    }
  }
  int G[2];
  double scale[2];
  for (int a = 0; a < 2; ++a)
  {
    const double extent = std::max(hi[a] - lo[a], 1e-300);
    G[a] = static_cast<int>(std::clamp(extent / std::max(mean[a], 1e-300), 1.0, 1024.0));
    scale[a] = G[a] / extent;
  }
  auto bins = [&](uint32_t f, int range[4])
  {
    const double* box = this->Projected[f].Box;
    for (int a = 0; a < 2; ++a)
    {
      range[2 * a] = static_cast<int>(std::clamp((box[a] - lo[a]) * scale[a], 0.0, G[a] - 1.0));
      range[2 * a + 1] =
        static_cast<int>(std::clamp((box[2 + a] - lo[a]) * scale[a], 0.0, G[a] - 1.0));
    }
  };
  this->BinStart.assign(static_cast<size_t>(G[0]) * G[1] + 1, 0);
  for (int pass = 0; pass < 2; ++pass)
  {
    for (const uint32_t f : this->Entry)
    {
      int r[4];
      bins(f, r);
      const Flat& face = this->Projected[f];
      for (int y = r[2]; y <= r[3]; ++y)
      {
        for (int x = r[0]; x <= r[1]; ++x)
        {
          if (pass == 0)
          {
            ++this->BinStart[y * G[0] + x + 1];
          }
          else
          {
            this->BinFaces[this->BinStart[y * G[0] + x]++] = {
              { static_cast<float>(face.Box[0]), static_cast<float>(face.Box[1]),
                static_cast<float>(face.Box[2]), static_cast<float>(face.Box[3]) },
              static_cast<float>(face.Far), f
            };
          }
        }
      }
    }
    if (pass == 0)
    {
      // the work: every entry face in the bins of every exit face; too much
      // (faces overlapping deep on the screen, as in a mesh riddled with
      // holes): no pairs this frame
      size_t work = 0;
      for (const uint32_t f : this->Exit)
      {
        int r[4];
        bins(f, r);
        for (int y = r[2]; y <= r[3]; ++y)
        {
          for (int x = r[0]; x <= r[1]; ++x)
          {
            work += this->BinStart[y * G[0] + x + 1];
          }
        }
      }
      if (work > PairBudget * n)
      {
        return false;
      }
      std::partial_sum(this->BinStart.begin(), this->BinStart.end(), this->BinStart.begin());
      this->BinFaces.resize(this->BinStart.back());
    }
  }
  // filled: bin b is BinFaces[BinStart[b - 1] .. BinStart[b]) (from 0 for b = 0),
  // each farthest first
  for (size_t b = 0; b + 1 < this->BinStart.size(); ++b)
  {
    std::sort(this->BinFaces.begin() + (b ? this->BinStart[b - 1] : 0),
      this->BinFaces.begin() + this->BinStart[b],
      [](const Binned& p, const Binned& q) { return p.Far > q.Far; });
  }
  // pairs: an exit face f of cell A, an entry face g of cell B behind it over their overlap
  this->Stamp.assign(nf, UINT32_MAX);
  this->Pairs.clear();
  for (const uint32_t f : this->Exit)
  {
    int range[4];
    bins(f, range);
    const uint32_t cellF = this->BoundarySlots[f] / 4;
    const float* gf = planes + 4 * this->BoundarySlots[f];
    const Flat& rf = this->Projected[f];
    double size = 0;
    for (int j = 0; j < 3; ++j)
    {
      const Vec e = Sub(Corner(this->BoundaryCorners.data() + 9 * f, j),
        Corner(this->BoundaryCorners.data() + 9 * f, (j + 1) % 3));
      size = std::max(size, Dot(e, e));
    }
    const double tolerance = 1e-5 * std::sqrt(size); // coincident faces: B is behind
    const float box[4] = { static_cast<float>(rf.Box[0]), static_cast<float>(rf.Box[1]),
      static_cast<float>(rf.Box[2]), static_cast<float>(rf.Box[3]) };
    const float near = static_cast<float>(rf.Near - tolerance);
    for (int y = range[2]; y <= range[3]; ++y)
    {
      for (int x = range[0]; x <= range[1]; ++x)
      {
        const size_t bin = static_cast<size_t>(y) * G[0] + x;
        for (uint32_t i = bin ? this->BinStart[bin - 1] : 0; i < this->BinStart[bin]; ++i)
        {
          const Binned& entry = this->BinFaces[i];
          if (entry.Far < near)
          {
            break; // it and those after it wholly in front
          }
          if (entry.Box[0] > box[2] || entry.Box[2] < box[0] || entry.Box[1] > box[3] ||
            entry.Box[3] < box[1])
          {
            continue; // apart
          }
          const uint32_t g = entry.Face;
          const uint32_t cellG = this->BoundarySlots[g] / 4;
          if (this->Stamp[g] == f || cellG == cellF)
          {
            continue; // met in another bin, or the same cell
          }
          this->Stamp[g] = f;
          const Flat& rg = this->Projected[g];
          // behind, in front, or (neither's plane separates them) ask the
          // overlap; the eye is on A's side of f, and outside B across g
          const float* gg = planes + 4 * this->BoundarySlots[g];
          const int gBehind = Sides(gf, 1.0, this->BoundaryCorners.data() + 9 * g);
          const int fFront = gBehind ? 0 : -Sides(gg, -1.0, this->BoundaryCorners.data() + 9 * f);
          if (gBehind < 0 || (!gBehind && fFront < 0) || !Overlaps(rf, rg))
          {
            continue; // in front, or apart, or touching along an edge
          }
          if (!gBehind && !fFront)
          {
            // where the ray through a point of the overlap meets each face's plane
            double point[2];
            if (!(Overlap(rf, rg, point) > 1e-9 * std::min(Area(rf), Area(rg))))
            {
              continue;
            }
            Vec origin = E, ray = D;
            for (int c = 0; c < 3; ++c)
            {
              (perspective ? ray : origin)[c] += point[0] * U[c] + point[1] * V[c];
            }
            auto depth = [&](const float* h)
            {
              return -(h[0] * origin[0] + h[1] * origin[1] + h[2] * origin[2] + h[3]) /
                (h[0] * ray[0] + h[1] * ray[1] + h[2] * ray[2]);
            };
            if (depth(gg) < depth(gf) - tolerance)
            {
              continue;
            }
          }
          this->Pairs.push_back(cellG);
          this->Pairs.push_back(
            cellF | (this->BoundaryFolded[f] || this->BoundaryFolded[g] ? SoftPair : 0u));
        }
      }
    }
  }
  // cell B before cell A: A waits for B
  this->AfterStart.assign(n + 1, 0);
  for (size_t i = 0; i < this->Pairs.size(); i += 2)
  {
    ++this->AfterStart[this->Pairs[i] + 1];
    ++this->InDegree[this->Pairs[i + 1] & ~SoftPair];
  }
  std::partial_sum(this->AfterStart.begin(), this->AfterStart.end(), this->AfterStart.begin());
  this->After.resize(this->Pairs.size() / 2);
  for (size_t i = 0; i < this->Pairs.size(); i += 2)
  {
    this->After[this->AfterStart[this->Pairs[i]]++] = this->Pairs[i + 1];
  }
  for (size_t c = n; c > 0; --c)
  {
    this->AfterStart[c] = this->AfterStart[c - 1];
  }
  this->AfterStart[0] = 0;
  return true;
}
}

namespace ppi
{
void ScalarPlanes(const float* planes, const float* points, const uint32_t* tets, size_t n,
  std::vector<double>& out)
{
  out.assign(4 * n, 0.0);
  for (size_t c = 0; c < n; ++c)
  {
    for (int k = 0; k < 4; ++k)
    {
      const float* g = planes + 16 * c + 4 * k;
      const double s = points[4 * tets[4 * c + k] + 3];
      for (int a = 0; a < 4; ++a)
      {
        out[4 * c + a] += s * g[a];
      }
    }
  }
}

void OrderPieces(const std::vector<uint32_t>& order, const uint32_t* cellNodes, bool split,
  const std::vector<float>& nodes, const double* scalarPlanes, const double eye[3],
  const double direction[3], bool perspective, std::vector<uint32_t>& pieces)
{
  // a cut cell has one piece per interval it spans: each chunk of the order
  // counts its pieces, then fills its own part of the list
  const size_t n = order.size(), grain = 32768;
  const size_t chunks = ParallelBlocks(n, grain);
  std::vector<size_t> start(chunks + 1, 0);
  ParallelFor(n, grain,
    [&](size_t chunk, size_t begin, size_t end)
    {
      size_t count = 0;
      for (size_t i = begin; i < end; ++i)
      {
        if (i + 16 < end)
        {
          __builtin_prefetch(cellNodes + 2 * order[i + 16]); // cells in visibility order: far apart
        }
        const uint32_t c = order[i], lo = cellNodes[2 * c], hi = cellNodes[2 * c + 1];
        count += split && lo < hi ? hi - lo + 1 : 1;
      }
      start[chunk + 1] = 2 * count;
    });
  for (size_t chunk = 0; chunk < chunks; ++chunk)
  {
    start[chunk + 1] += start[chunk];
  }
  pieces.resize(start[chunks]); // keeps its capacity: no allocation once grown
  ParallelFor(n, grain,
    [&](size_t chunk, size_t begin, size_t end)
    {
      uint32_t* out = pieces.data() + start[chunk];
      const auto add = [&out](uint32_t cell, uint32_t interval)
      {
        *out++ = cell;
        *out++ = interval;
      };
      for (size_t i = begin; i < end; ++i)
      {
        if (i + 16 < end)
        {
          __builtin_prefetch(cellNodes + 2 * order[i + 16]);
          __builtin_prefetch(scalarPlanes + 4 * order[i + 16]);
        }
        const uint32_t c = order[i], lo = cellNodes[2 * c], hi = cellNodes[2 * c + 1];
        if (!split || lo >= hi)
        {
          add(c, lo);
          continue;
        }
        // the cell's scalar at the eye (perspective) or its rate along the view
        const double* p = scalarPlanes + 4 * c;
        const double value = perspective
          ? p[0] * eye[0] + p[1] * eye[1] + p[2] * eye[2] + p[3]
          : p[0] * direction[0] + p[1] * direction[1] + p[2] * direction[2];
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
    });
}
}
