// Tests of the VTK-free maths core against ../shared/psi test vectors.
// Usage: TestPsiCore <psi_vectors.csv> <segment_vectors.csv>
#include "ppiPsi.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace
{
std::vector<std::vector<double>> ReadCsv(const char* path)
{
  std::vector<std::vector<double>> rows;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line); // header
  while (std::getline(in, line))
  {
    std::vector<double> row;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ','))
    {
      row.push_back(std::strtod(cell.c_str(), nullptr));
    }
    rows.push_back(row);
  }
  return rows;
}

int failures = 0;
void Check(bool ok, const char* what, double got, double want, double a, double b)
{
  if (!ok && failures++ < 20)
  {
    std::printf("FAIL %s(a=%.17g, b=%.17g): got %.17g want %.17g\n", what, a, b, got, want);
  }
}
}

int main(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::printf("usage: %s psi_vectors.csv segment_vectors.csv\n", argv[0]);
    return 1;
  }
  // 1. Psi and zeta against the 20-digit vectors.
  auto psiRows = ReadCsv(argv[1]);
  auto segRows = ReadCsv(argv[2]);
  if (psiRows.size() != 526 || segRows.size() != 200)
  {
    std::printf("FAIL: expected 526 Psi and 200 segment vectors, read %zu and %zu from %s, %s\n",
      psiRows.size(), segRows.size(), argv[1], argv[2]);
    return 1;
  }
  double worstPsi = 0;
  for (const auto& r : psiRows)
  {
    const double a = r[0], b = r[1], psi = r[2], zeta = r[3];
    const double got = ppi::Psi(a, b);
    if (psi > 1e-300)
    {
      const double rel = std::abs(got - psi) / psi;
      worstPsi = std::max(worstPsi, rel);
      Check(rel <= 1e-12, "Psi", got, psi, a, b);
    }
    else
    {
      Check(std::abs(got) <= 1e-300, "Psi", got, psi, a, b);
    }
    const double z = ppi::Zeta(a, b);
    const double ztol = std::max(1e-300, zeta * std::max(1.0, 0.5 * (a + b)) * 4e-16);
    Check(std::abs(z - zeta) <= ztol, "Zeta", z, zeta, a, b);
    // bounds of NOTES section 1: zeta <= Psi <= min(1, 2/a, sqrt(pi/(2b)))
    Check(got >= z * (1 - 1e-14) && got <= 1 + 1e-15, "PsiBounds", got, psi, a, b);
  }
  std::printf(
    "Psi: %zu vectors, worst relative error %.3g (bound 1e-12)\n", psiRows.size(), worstPsi);

  // 2. Segment colour and alpha against direct quadrature.
  double worstColor = 0, worstAlpha = 0;
  for (const auto& r : segRows)
  {
    const ppi::Segment s = ppi::IntegrateSegment(r[0], r[1], r[2], r[3], r[4]);
    const double ec = std::abs(s.Color - r[5]), ea = std::abs(s.Alpha - r[6]);
    worstColor = std::max(worstColor, ec);
    worstAlpha = std::max(worstAlpha, ea);
    Check(ec <= 1e-15 + 1e-13 * std::abs(r[5]), "SegmentColor", s.Color, r[5], r[0] * r[2],
      r[1] * r[2]);
    Check(ea <= 1e-15 + 1e-13 * std::abs(r[6]), "SegmentAlpha", s.Alpha, r[6], r[0] * r[2],
      r[1] * r[2]);
    // thin segments: relative accuracy through the series complements
    if (r[5] > 0 && r[2] <= 1e-6)
    {
      Check(std::abs(s.Color - r[5]) <= 1e-12 * r[5], "ThinColorRel", s.Color, r[5], r[0], r[1]);
    }
  }
  std::printf(
    "Segments: %zu vectors, worst colour error %.3g, alpha error %.3g (bound 1e-15 abs)\n",
    segRows.size(), worstColor, worstAlpha);

  // 3. Table interpolation error: u index against the figures of NOTES section 4
  //    (max over log-uniform tau D in [1e-4, 1e5]), and u better than gamma.
  const int sizes[] = { 64, 256, 512, 1024 };
  const double boundU[] = { 2.0e-3, 2.5e-4, 7.0e-5, 1.6e-5 };
  const double boundGamma[] = { 4.0e-2, 2.0e-2, 1.4e-2, 1.0e-2 };
  unsigned long long state = 12345;
  auto uniform = [&state]()
  {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  for (int t = 0; t < 4; ++t)
  {
    const int n = sizes[t];
    const auto& tu = ppi::PsiTable(n, ppi::PsiIndex::Sqrt);
    const auto& tg = ppi::PsiTable(n, ppi::PsiIndex::Gamma);
    double maxU = 0, maxG = 0, sumU = 0;
    const int samples = 200000;
    for (int i = 0; i < samples; ++i)
    {
      const double a = std::pow(10.0, -4 + 9 * uniform());
      const double b = std::pow(10.0, -4 + 9 * uniform());
      const double exact = ppi::Psi(a, b);
      const double eu = std::abs(ppi::PsiFromTable(tu, n, ppi::PsiIndex::Sqrt, a, b) - exact);
      const double eg = std::abs(ppi::PsiFromTable(tg, n, ppi::PsiIndex::Gamma, a, b) - exact);
      maxU = std::max(maxU, eu);
      maxG = std::max(maxG, eg);
      sumU += eu * eu;
    }
    std::printf("Table %4d: u max %.3g rms %.3g (bound %.2g); gamma max %.3g (bound %.2g)\n", n,
      maxU, std::sqrt(sumU / samples), boundU[t], maxG, boundGamma[t]);
    Check(maxU <= boundU[t], "TableU", maxU, boundU[t], n, 0);
    Check(maxG <= boundGamma[t], "TableGamma", maxG, boundGamma[t], n, 0);
    Check(maxU < maxG, "UBeatsGamma", maxU, maxG, n, 0);
    // corners: exact values at the grid points Psi(0,0)=1 and the limit row 0
    Check(tu[0] == 1.0f && tu[n - 1] == 0.0f && tu[static_cast<size_t>(n) * n - 1] == 0.0f,
      "TableCorners", tu[0], 1.0, n, 0);
  }
  // 4. The mapper's table (fourth-root index) over the whole domain: a dense
  //    log grid of tau D from 1e-8 to 1e12 (100 per decade) plus 0 and
  //    infinity, front and back; the index computed in float as the shader does.
  std::vector<double> depths = { 0.0 };
  for (int k = -800; k <= 1200; ++k)
  {
    depths.push_back(std::pow(10.0, k / 100.0));
  }
  depths.push_back(std::numeric_limits<double>::infinity());
  const int domainSizes[] = { 256, 512, 1024 };
  const double domainBound[] = { 1e-4, 1e-5, 3e-6 };
  for (int t = 0; t < 3; ++t)
  {
    const int n = domainSizes[t];
    const auto& t4 = ppi::PsiTable(n, ppi::PsiIndex::FourthRoot);
    const auto& t2 = ppi::PsiTable(n, ppi::PsiIndex::Sqrt);
    double max4 = 0, max2 = 0, wa = 0, wb = 0;
    for (const double a : depths)
    {
      for (const double b : depths)
      {
        const double exact = ppi::Psi(a, b);
        const double e4 =
          std::abs(ppi::PsiFromTable(t4, n, ppi::PsiIndex::FourthRoot, a, b) - exact);
        if (e4 > max4)
        {
          max4 = e4;
          wa = a;
          wb = b;
        }
        max2 =
          std::max(max2, std::abs(ppi::PsiFromTable(t2, n, ppi::PsiIndex::Sqrt, a, b) - exact));
      }
    }
    std::printf(
      "Table %4d, whole domain [0, inf]: fourth root max %.3g (at %.3g, %.3g; bound %.2g), "
      "square root %.3g\n",
      n, max4, wa, wb, domainBound[t], max2);
    Check(max4 <= domainBound[t], "TableWholeDomain", max4, domainBound[t], n, 0);
    Check(max4 < max2, "FourthRootBeatsSqrt", max4, max2, n, 0);
    Check(t4[0] == 1.0f && t4[n - 1] == 0.0f && t4[static_cast<size_t>(n) * n - 1] == 0.0f,
      "TableCornersFourthRoot", t4[0], 1.0, n, 0);
  }
  std::printf("%d failures\n", failures);
  return failures == 0 ? 0 : 1;
}
