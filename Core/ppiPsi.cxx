#include "ppiPsi.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <utility>

namespace ppi
{
namespace
{
constexpr double kPi = 3.14159265358979323846;
constexpr double kInvSqrtPi = 0.56418958354775628695;
constexpr int kOrder = 18; // series order for a + b < 1 (truncation < 1e-21)

// Psi = sum_n sum_k Coef[n][k] a^(n-k) b^k, from
// Psi = sum_n (-1)^n/n! int_0^1 (a p + b q)^n ds, p = s - s^2/2, q = s^2/2.
// ZetaCoef holds the same expansion of zeta = exp(-(a+b)/2).
struct SeriesCoefficients
{
  double Psi[kOrder + 1][kOrder + 1] = {};
  double Zeta[kOrder + 1][kOrder + 1] = {};
  SeriesCoefficients()
  {
    auto binom = [](int n, int k)
    {
      long double r = 1;
      for (int i = 1; i <= k; ++i)
      {
        r = r * (n - k + i) / i;
      }
      return r;
    };
    long double fact = 1;
    for (int n = 0; n <= kOrder; ++n)
    {
      if (n > 0)
      {
        fact *= n;
      }
      const long double sign = (n % 2) ? -1.0L : 1.0L;
      for (int k = 0; k <= n; ++k)
      {
        const int m = n - k;
        // int_0^1 (s - s^2/2)^m (s^2/2)^k ds
        long double c = 0;
        for (int j = 0; j <= m; ++j)
        {
          c += binom(m, j) * std::pow(-0.5L, j) / (m + 2 * k + j + 1);
        }
        c /= std::pow(2.0L, k);
        this->Psi[n][k] = static_cast<double>(sign / fact * binom(n, k) * c);
        this->Zeta[n][k] = static_cast<double>(sign / (fact * std::pow(2.0L, n)) * binom(n, k));
      }
    }
  }
};

const SeriesCoefficients& Coefficients()
{
  static const SeriesCoefficients coefficients;
  return coefficients;
}

// sum over orders lo..kOrder of (psiWeight * Psi + zetaWeight * Zeta) terms,
// smallest terms first.
double Series(double a, double b, int lo, double psiWeight, double zetaWeight)
{
  const SeriesCoefficients& c = Coefficients();
  double pa[kOrder + 1], pb[kOrder + 1];
  pa[0] = pb[0] = 1.0;
  for (int n = 1; n <= kOrder; ++n)
  {
    pa[n] = pa[n - 1] * a;
    pb[n] = pb[n - 1] * b;
  }
  double sum = 0;
  for (int n = kOrder; n >= lo; --n)
  {
    double term = 0;
    for (int k = 0; k <= n; ++k)
    {
      term += (psiWeight * c.Psi[n][k] + zetaWeight * c.Zeta[n][k]) * pa[n - k] * pb[k];
    }
    sum += term;
  }
  return sum;
}

// exp(x*x) with x*x split exactly into hi + lo.
double ExpSquare(double x)
{
  const double hi = x * x;
  const double lo = std::fma(x, x, -hi);
  return std::exp(hi) * (1.0 + lo);
}
}

double Erfcx(double x)
{
  if (x < 26.0)
  {
    return ExpSquare(x) * std::erfc(x);
  }
  // asymptotic: 1/(x sqrt(pi)) sum_n (-1)^n (2n-1)!! / (2x^2)^n
  const double w = 1.0 / (2.0 * x * x);
  double term = 1, sum = 1;
  for (int n = 1; n < 12; ++n)
  {
    term *= -(2 * n - 1) * w;
    sum += term;
  }
  return kInvSqrtPi / x * sum;
}

double Dawson(double x)
{
  if (x < 0.2)
  {
    // x sum_n (-2x^2)^n / (2n+1)!!
    const double x2 = x * x;
    double term = x, sum = x;
    for (int n = 1; n < 12; ++n)
    {
      term *= -2.0 * x2 / (2 * n + 1);
      sum += term;
    }
    return sum;
  }
  if (x > 10.0)
  {
    // asymptotic: 1/(2x) sum_n (2n-1)!! / (2x^2)^n
    const double w = 1.0 / (2.0 * x * x);
    double term = 1, sum = 1;
    for (int n = 1; n < 14; ++n)
    {
      term *= (2 * n - 1) * w;
      sum += term;
    }
    return 0.5 / x * sum;
  }
  // Rybicki: F(x) = lim_{h->0} 1/sqrt(pi) sum_{n odd} exp(-(x - n h)^2) / n,
  // error ~ exp(-(pi / 2h)^2) = 2e-27 at h = 0.2. With n = n0 + i:
  // exp(-(xp - i h)^2) = exp(-xp^2) exp(2 xp h)^i exp(-(i h)^2).
  constexpr double h = 0.2;
  constexpr int m = 33;
  static const std::array<double, m + 1> gauss = []
  {
    std::array<double, m + 1> g{};
    for (int i = 0; i <= m; ++i)
    {
      g[i] = std::exp(-(i * h) * (i * h));
    }
    return g;
  }();
  const int n0 = 2 * static_cast<int>(std::lround(0.5 * x / h));
  const double xp = x - n0 * h;
  const double e1 = std::exp(2.0 * xp * h), e2 = e1 * e1;
  double up = e1, down = 1.0 / e1; // exp(2 xp h)^(+-i), i odd
  double sum = 0;
  for (int i = 1; i <= m; i += 2)
  {
    sum += gauss[i] * (up / (n0 + i) + down / (n0 - i));
    up *= e2;
    down /= e2;
  }
  return kInvSqrtPi * std::exp(-xp * xp) * sum;
}

double Zeta(double a, double b)
{
  return std::exp(-0.5 * (a + b));
}

double Psi(double a, double b)
{
  if (std::isinf(a) || std::isinf(b))
  {
    return 0.0;
  }
  if (a + b < 1.0)
  {
    return Series(a, b, 0, 1.0, 0.0);
  }
  const double d = b - a;
  if (d > 0)
  {
    const double r = std::sqrt(2.0 * d);
    return std::sqrt(kPi / (2.0 * d)) * (Erfcx(a / r) - Zeta(a, b) * Erfcx(b / r));
  }
  if (d < 0)
  {
    const double r = std::sqrt(-2.0 * d);
    return std::sqrt(-2.0 / d) * (Dawson(a / r) - Zeta(a, b) * Dawson(b / r));
  }
  return -std::expm1(-a) / a;
}

double OneMinusPsi(double a, double b)
{
  if (a + b < 1.0)
  {
    return -Series(a, b, 1, 1.0, 0.0);
  }
  return 1.0 - Psi(a, b);
}

double PsiMinusZeta(double a, double b)
{
  if (a + b < 1.0)
  {
    return Series(a, b, 1, 1.0, -1.0);
  }
  return Psi(a, b) - Zeta(a, b);
}

Segment IntegrateSegment(double tauF, double tauB, double D, double cF, double cB)
{
  if (!(D > 0))
  {
    return { 0.0, 0.0 };
  }
  const double a = tauF * D;
  const double b = tauB * D;
  return { cF * OneMinusPsi(a, b) + cB * PsiMinusZeta(a, b), -std::expm1(-0.5 * (a + b)) };
}

std::vector<float> PsiSeriesCoefficients(int maxOrder)
{
  std::vector<float> c;
  for (int n = 0; n <= std::min(maxOrder, kOrder); ++n)
  {
    for (int k = 0; k <= n; ++k)
    {
      c.push_back(static_cast<float>(Coefficients().Psi[n][k]));
    }
  }
  return c;
}

double IndexFromDepth(PsiIndex kind, double x)
{
  if (std::isinf(x))
  {
    return 1.0;
  }
  switch (kind)
  {
    case PsiIndex::Gamma:
      return x / (1.0 + x);
    case PsiIndex::Sqrt:
      return 1.0 - 1.0 / std::sqrt(1.0 + x);
    default:
      return 1.0 - 1.0 / std::sqrt(std::sqrt(1.0 + x));
  }
}

double DepthFromIndex(PsiIndex kind, double p)
{
  if (p >= 1.0)
  {
    return std::numeric_limits<double>::infinity();
  }
  if (kind == PsiIndex::Gamma)
  {
    return p / (1.0 - p);
  }
  const double q = 1.0 - p;
  const double q2 = q * q;
  return kind == PsiIndex::Sqrt ? 1.0 / q2 - 1.0 : 1.0 / (q2 * q2) - 1.0;
}

const std::vector<float>& PsiTable(int n, PsiIndex kind)
{
  static std::mutex mutex;
  static std::map<std::pair<int, PsiIndex>, std::vector<float>> tables;
  std::lock_guard<std::mutex> lock(mutex);
  std::vector<float>& table = tables[{ n, kind }];
  if (table.empty() && n >= 2)
  {
    table.resize(static_cast<size_t>(n) * n);
    std::vector<double> depth(n);
    for (int i = 0; i < n; ++i)
    {
      depth[i] = DepthFromIndex(kind, static_cast<double>(i) / (n - 1));
    }
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        table[static_cast<size_t>(j) * n + i] = static_cast<float>(Psi(depth[i], depth[j]));
      }
    }
  }
  return table;
}

double PsiFromTable(const std::vector<float>& table, int n, PsiIndex kind, double a, double b)
{
  // The index exactly as the shader computes it (float32, GLSL built-ins).
  glm::vec2 x(static_cast<float>(a), static_cast<float>(b));
  glm::vec2 p = kind == PsiIndex::Gamma ? x / (1.0f + x)
    : kind == PsiIndex::Sqrt            ? 1.0f - glm::inversesqrt(1.0f + x)
                                        : 1.0f - glm::inversesqrt(glm::sqrt(1.0f + x));
  p = glm::clamp(p, 0.0f, 1.0f);
  // texel-centre coordinate (p (N-1) + 0.5) / N maps back to texel space p (N-1)
  const double fx = p.x * (n - 1.0), fy = p.y * (n - 1.0);
  const int i0 = std::min(static_cast<int>(fx), n - 2), j0 = std::min(static_cast<int>(fy), n - 2);
  const double wx = fx - i0, wy = fy - j0;
  auto at = [&](int i, int j)
  { return static_cast<double>(table[static_cast<size_t>(j) * n + i]); };
  return (1 - wy) * ((1 - wx) * at(i0, j0) + wx * at(i0 + 1, j0)) +
    wy * ((1 - wx) * at(i0, j0 + 1) + wx * at(i0 + 1, j0 + 1));
}
}
