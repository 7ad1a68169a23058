#include "ppiTransferFunction.h"

#include <algorithm>
#include <cmath>

namespace ppi
{
double TauFromOpacity(double opacity, double unitDistance, Attenuation convention)
{
  const double a = std::min(1.0, std::max(0.0, opacity));
  if (convention == Attenuation::Linear)
  {
    return a / unitDistance;
  }
  return a >= 1.0 ? HUGE_VAL : -std::log1p(-a) / unitDistance;
}

std::vector<size_t> KeyNodes(
  const TransferFunction& tf, double colourTolerance, double tauTolerance)
{
  const size_t n = tf.Nodes.size();
  std::vector<size_t> kept;
  if (n == 0)
  {
    return kept;
  }
  // is every node strictly between a and b on the straight line from a to b?
  const auto straight = [&tf, colourTolerance, tauTolerance](size_t a, size_t b)
  {
    const double xa = tf.Nodes[a], xb = tf.Nodes[b];
    const auto& va = tf.Values[a];
    const auto& vb = tf.Values[b];
    for (size_t i = a + 1; i < b; ++i)
    {
      const double w = (tf.Nodes[i] - xa) / (xb - xa);
      const auto& v = tf.Values[i];
      for (int c = 0; c < 3; ++c)
      {
        if (!(std::fabs(v[c] - ((1 - w) * va[c] + w * vb[c])) <= colourTolerance))
        {
          return false;
        }
      }
      const double big = std::max({ va[3], vb[3], v[3] });
      if (!std::isfinite(big) || big >= 1e30 ||
        !(std::fabs(v[3] - ((1 - w) * va[3] + w * vb[3])) <= tauTolerance * big))
      {
        return false;
      }
    }
    return true;
  };
  const size_t window = 64; // merge at most this many intervals into one
  kept.push_back(0);
  for (size_t a = 0; a + 1 < n;)
  {
    size_t b = a + 1;
    while (b + 1 < n && b + 1 - a <= window && straight(a, b + 1))
    {
      ++b;
    }
    kept.push_back(b);
    a = b;
  }
  return kept;
}

std::size_t TransferFunction::Interval(double s) const
{
  return static_cast<size_t>(
    std::upper_bound(this->Nodes.begin(), this->Nodes.end(), s) - this->Nodes.begin());
}

std::array<double, 4> TransferFunction::EvaluateIn(std::size_t j, double s) const
{
  if (this->Nodes.empty())
  {
    return { 0, 0, 0, 0 };
  }
  if (j == 0)
  {
    return this->Values.front();
  }
  if (j >= this->Nodes.size())
  {
    return this->Values.back();
  }
  const double x0 = this->Nodes[j - 1], x1 = this->Nodes[j];
  const double w = x1 > x0 ? std::max(0.0, std::min(1.0, (s - x0) / (x1 - x0))) : 0.0;
  std::array<double, 4> v;
  for (int c = 0; c < 4; ++c)
  {
    const double v0 = this->Values[j - 1][c], v1 = this->Values[j][c];
    // written so that an infinite attenuation at one end stays infinite, never NaN
    v[c] = w <= 0 ? v0 : (w >= 1 ? v1 : (v0 == v1 ? v0 : (1 - w) * v0 + w * v1));
  }
  return v;
}

std::array<double, 4> TransferFunction::Evaluate(double s) const
{
  if (this->Nodes.empty())
  {
    return { 0, 0, 0, 0 };
  }
  if (!(s > this->Nodes.front()))
  {
    return this->Values.front();
  }
  return this->EvaluateIn(this->Interval(s), s);
}

ScalarFrame ScalarFrame::ForRange(double lo, double hi)
{
  ScalarFrame frame;
  if (!(lo <= hi) || !std::isfinite(lo) || !std::isfinite(hi))
  {
    return frame; // no finite data: the identity
  }
  frame.Shift = 0.5 * lo + 0.5 * hi; // no overflow for ranges near the double limit
  const double half = 0.5 * hi - 0.5 * lo;
  frame.Scale = half > 0 && 1.0 / half < HUGE_VAL ? 1.0 / half : 1.0;
  return frame;
}

double ScalarFrame::operator()(double x) const
{
  if (!std::isfinite(x))
  {
    return x; // NaN and infinite scalars stay what they are (their cells are not drawn)
  }
  const double y = (x - this->Shift) * this->Scale;
  return std::max(-Limit, std::min(Limit, y));
}

void NodeBrackets(const std::vector<float>& nodes, const float* values, size_t count, size_t stride,
  std::vector<uint32_t>& brackets)
{
  brackets.resize(2 * count);
  for (size_t i = 0; i < count; ++i)
  {
    const float s = values[i * stride];
    const bool finite = std::isfinite(s);
    brackets[2 * i] = finite
      ? static_cast<uint32_t>(std::upper_bound(nodes.begin(), nodes.end(), s) - nodes.begin())
      : 0;
    brackets[2 * i + 1] = finite
      ? static_cast<uint32_t>(std::lower_bound(nodes.begin(), nodes.end(), s) - nodes.begin())
      : 0;
  }
}

bool CellNodes(const uint32_t* tets, size_t ncells, bool cellData,
  const std::vector<uint32_t>& brackets, const float* values, size_t stride,
  std::vector<uint32_t>& cellNodes)
{
  cellNodes.resize(2 * ncells);
  bool cut = false;
  for (size_t c = 0; c < ncells; ++c)
  {
    uint32_t first = UINT32_MAX, last = 0;
    bool finite = true;
    for (int k = 0; k < (cellData ? 1 : 4); ++k)
    {
      const size_t i = cellData ? c : tets[4 * c + k];
      first = std::min(first, brackets[2 * i]);
      last = std::max(last, brackets[2 * i + 1]);
      finite = finite && std::isfinite(values[i * stride]);
    }
    cellNodes[2 * c] = first;
    cellNodes[2 * c + 1] = cellData || !finite ? first : std::max(first, last);
    cut = cut || cellNodes[2 * c] < cellNodes[2 * c + 1];
  }
  return cut;
}
}
