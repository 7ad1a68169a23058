#include "ppiSort.h"

#include <cstring>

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
