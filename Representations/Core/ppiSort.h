/**
 * @file ppiSort.h
 * @brief Back-to-front ordering of cells by centroid depth, VTK-free: an LSD
 * radix sort on 32-bit keys (linear in the number of cells, no allocation
 * once the buffers have grown).
 */
#ifndef ppiSort_h
#define ppiSort_h

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ppi
{
class DepthSorter
{
public:
  /**
   * Fills order with the cell indices 0..n-1, farthest first. centroids: xyz
   * per cell. perspective: depth = squared distance to eye; otherwise depth =
   * dot(centroid, direction) with direction pointing away from the viewer.
   */
  void Sort(const float* centroids, size_t n, const double eye[3], const double direction[3],
    bool perspective, std::vector<uint32_t>& order);

  /**
   * The same with power distances: spheres holds xyz = circumcentre, w =
   * |c|^2 - r^2 (the power of the origin; stays moderate for the huge spheres
   * of slivers) per cell, in double; depth = |eye|^2 - 2 eye.c + w
   * = |c - eye|^2 - r^2 (perspective) or dot(c, direction) (parallel). For a Delaunay mesh this order is a correct
   * visibility order (Edelsbrunner 1989); for other meshes it is a heuristic
   * that, unlike the centroid, accounts for cell size. Ties (cospherical
   * cells) keep the centroid order.
   */
  void SortPower(const double* spheres, const float* centroids, size_t n, const double eye[3],
    const double direction[3], bool perspective, std::vector<uint32_t>& order);

private:
  void RadixSort(std::vector<uint32_t>& order);
  std::vector<uint32_t> Keys, KeysTmp, OrderTmp, OrderTmp2;
};
}

#endif
