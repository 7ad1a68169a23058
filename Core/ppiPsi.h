/**
 * @file ppiPsi.h
 * @brief The partial pre-integration maths, VTK-free: Psi, the exact segment
 * integral and the Psi lookup table. The one home of these formulas; the
 * mapper, the reference renderer, the tests and the benchmark all call it.
 *
 * Convention (front-origin, as vtkUnstructuredGridPartialPreIntegration): a
 * segment of length D runs from the front (s=0) to the back (s=1); attenuation
 * and colour are linear in s. With a = tau_f D, b = tau_b D:
 *   Psi(a,b) = int_0^1 exp(-(a s + (b-a) s^2/2)) ds,  zeta = exp(-(a+b)/2)
 *   colour   = C_f (1 - Psi) + C_b (Psi - zeta)  (premultiplied), alpha = 1 - zeta
 * See ../shared/psi/NOTES.md for the derivation and the stable forms.
 */
#ifndef ppiPsi_h
#define ppiPsi_h

#include <cstddef>
#include <vector>

namespace ppi
{
/// Faddeeva-type helpers, double precision (relative error ~1e-15).
double Erfcx(double x);  // exp(x^2) erfc(x), x >= 0
double Dawson(double x); // exp(-x^2) int_0^x exp(t^2) dt, x >= 0

/// Psi(a, b) for a, b in [0, inf], relative error ~2e-15 everywhere.
double Psi(double a, double b);
/// 1 - Psi(a,b) and Psi(a,b) - zeta(a,b) without cancellation for thin segments.
double OneMinusPsi(double a, double b);
double PsiMinusZeta(double a, double b);
/// zeta = exp(-(a+b)/2).
double Zeta(double a, double b);

/// Exact integral of one linear segment for one colour channel.
struct Segment
{
  double Color; // premultiplied colour
  double Alpha; // 1 - zeta
};
Segment IntegrateSegment(double tauF, double tauB, double D, double cF, double cB);

/// Order of the series the GPU's closed-form mode evaluates for a + b < 1/4.
constexpr int PsiSeriesOrder = 5;

/// Coefficients c[n(n+1)/2 + k] of Psi = sum_{n<=maxOrder} sum_k c a^(n-k) b^k
/// (the series used for a + b < 1), for the GPU's closed-form mode.
std::vector<float> PsiSeriesCoefficients(int maxOrder);

/// Index parameterisations of the Psi table: p in [0,1] from x = tau D in [0, inf].
enum class PsiIndex
{
  Gamma,     // Moreland: gamma = x / (1 + x)
  Sqrt,      // u = 1 - 1/sqrt(1 + x): removes gamma's square-root edge (NOTES.md section 3)
  FourthRoot // u = 1 - (1 + x)^(-1/4): also the first-order edge of Sqrt for x > (N-1)^2,
             // where Psi ~ v erfcx(a v) in v = 1 - u; the mapper's (max error 5.2e-6 at
             // 512^2 over the whole domain, 0 and infinity included, against Sqrt's 2.4e-4)
};
double IndexFromDepth(PsiIndex kind, double x);
double DepthFromIndex(PsiIndex kind, double p); // p = 1 gives +inf

/**
 * N x N table of Psi sampled at p_i = i/(N-1) (front index along x, fastest;
 * back index along y), last row/column = the limit 0. Built once per (N, kind)
 * and shared by every caller in the process (thread-safe).
 */
const std::vector<float>& PsiTable(int n, PsiIndex kind = PsiIndex::FourthRoot);

/**
 * What the GPU computes: bilinear lookup with texel-centre addressing in an
 * N x N table (float texture, linear filter, clamp to edge). Mirrors the
 * shader's lookup so tests can bound the table error on the CPU.
 */
double PsiFromTable(const std::vector<float>& table, int n, PsiIndex kind, double a, double b);
}

#endif
