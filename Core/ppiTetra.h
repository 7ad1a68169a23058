/**
 * @file ppiTetra.h
 * @brief Geometry of one tetrahedron, VTK-free, double precision: the one
 * home of the formulas the mapper (sorting, visibility) and the exact
 * reference (ray intersection) share.
 */
#ifndef ppiTetra_h
#define ppiTetra_h

namespace ppi
{
/**
 * Barycentric half-spaces of the tetrahedron p: beta_k(x) = g[4k..4k+2] . x +
 * g[4k+3] is 1 at corner k and 0 on the opposite face (face k), so the cell
 * is where all four are >= 0 whatever its orientation. Returns six times the
 * signed volume; 0 (or not finite) for a degenerate cell, g then unset.
 */
double TetHalfSpaces(const double p[4][3], double g[16]);

/**
 * Circumsphere of p as (centre, power of the origin |c|^2 - r^2), the form
 * power-distance sorting needs: |x - c|^2 - r^2 = |x|^2 - 2 x.c + power. The
 * power is computed as |p0|^2 + 2 p0.(c - p0), which stays accurate for the
 * huge spheres of slivers. Returns false for a degenerate cell.
 */
bool TetPowerSphere(const double p[4][3], double centre[3], double& power);
}

#endif
