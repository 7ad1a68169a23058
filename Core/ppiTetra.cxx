#include "ppiTetra.h"

#include <cmath>

namespace ppi
{
namespace
{
void Edges(const double p[4][3], double e[3][3])
{
  for (int k = 0; k < 3; ++k)
  {
    for (int c = 0; c < 3; ++c)
    {
      e[k][c] = p[k + 1][c] - p[0][c];
    }
  }
}

double Det3(const double m[3][3])
{
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
    m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
    m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}
}

double TetHalfSpaces(const double p[4][3], double g[16])
{
  double e[3][3];
  Edges(p, e);
  // rows of the inverse of [e1 e2 e3] (as columns) = cross products / det
  const double c0[3] = { e[1][1] * e[2][2] - e[1][2] * e[2][1],
    e[1][2] * e[2][0] - e[1][0] * e[2][2], e[1][0] * e[2][1] - e[1][1] * e[2][0] };
  const double c1[3] = { e[2][1] * e[0][2] - e[2][2] * e[0][1],
    e[2][2] * e[0][0] - e[2][0] * e[0][2], e[2][0] * e[0][1] - e[2][1] * e[0][0] };
  const double c2[3] = { e[0][1] * e[1][2] - e[0][2] * e[1][1],
    e[0][2] * e[1][0] - e[0][0] * e[1][2], e[0][0] * e[1][1] - e[0][1] * e[1][0] };
  const double det = e[0][0] * c0[0] + e[0][1] * c0[1] + e[0][2] * c0[2];
  if (!(std::abs(det) > 0) || !std::isfinite(det))
  {
    return 0.0;
  }
  const double* rows[3] = { c0, c1, c2 };
  for (int k = 1; k < 4; ++k)
  {
    double offset = 0;
    for (int c = 0; c < 3; ++c)
    {
      g[4 * k + c] = rows[k - 1][c] / det;
      offset -= g[4 * k + c] * p[0][c];
    }
    g[4 * k + 3] = offset;
  }
  for (int c = 0; c < 4; ++c)
  {
    g[c] = (c == 3 ? 1.0 : 0.0) - g[4 + c] - g[8 + c] - g[12 + c];
  }
  return det;
}

bool TetPowerSphere(const double p[4][3], double centre[3], double& power)
{
  double e[3][3];
  Edges(p, e);
  const double det = Det3(e);
  if (!(std::abs(det) > 0) || !std::isfinite(det))
  {
    return false;
  }
  // 2 e_k . cc = |e_k|^2 for cc = c - p0 (Cramer's rule)
  double rhs[3], cc[3];
  for (int k = 0; k < 3; ++k)
  {
    rhs[k] = 0.5 * (e[k][0] * e[k][0] + e[k][1] * e[k][1] + e[k][2] * e[k][2]);
  }
  for (int j = 0; j < 3; ++j)
  {
    double m[3][3];
    for (int k = 0; k < 3; ++k)
    {
      for (int l = 0; l < 3; ++l)
      {
        m[k][l] = l == j ? rhs[k] : e[k][l];
      }
    }
    cc[j] = Det3(m) / det;
  }
  power = 0;
  for (int j = 0; j < 3; ++j)
  {
    centre[j] = p[0][j] + cc[j];
    power += p[0][j] * (p[0][j] + 2.0 * cc[j]); // |c|^2 - |cc|^2
  }
  return true;
}
}
