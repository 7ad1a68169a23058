/**
 * @file ppiOverlap.h
 * @brief Which cells of a tetrahedral mesh overlap another cell, VTK-free.
 *
 * A deformed mesh (a crash or forming result) can have cells whose interiors
 * intersect: inverted cells folded over their neighbours, and walls pushed
 * through each other. Along a ray through such cells no order of whole cells
 * composites the segments as the reference does (by their midpoints, per
 * ray); the mapper sorts the pixels these cells cover per pixel instead.
 */
#ifndef ppiOverlap_h
#define ppiOverlap_h

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ppi
{
/**
 * Whether tetrahedra a and b (4 corners each, xyz) overlap: no separating
 * plane among the 8 face planes and the 36 planes through an edge of each.
 * Touching (a shared face, edge or corner, a gap of zero) is apart; so is an
 * overlap thinner than 1e-6 of the pair's extent.
 */
bool TetsOverlap(const double a[4][3], const double b[4][3]);

/**
 * Marks in overlapping (one byte per cell, 1: overlaps some other cell) the
 * cells whose interiors intersect another's (TetsOverlap), found through a
 * uniform grid of the cells' bounding boxes, on every core. Two cells that
 * share a corner no inverted cell has (one of the orientation fewer cells
 * have, or flat) do not overlap: around such a corner the mesh is one sheet,
 * and two convex cells meeting there that overlapped anywhere would overlap
 * next to it too; those pairs are not tested. points: xyz, stride
 * floats apart; tets: 4 point ids per cell. planes (optional: 16 floats per
 * cell, the barycentric half-spaces beta_k(x) = dot(xyz, x) + w) speed it up:
 * a pair with one cell's corners all outside a face of the other (beta_k <=
 * 1e-5 at each, touching included) is apart without the double-precision
 * test, which so misses only overlaps thinner than 1e-5 of a cell. Returns
 * how many are marked.
 */
size_t OverlappingCells(const float* points, size_t stride, const uint32_t* tets, size_t n,
  std::vector<uint8_t>& overlapping, const float* planes = nullptr);
}

#endif
