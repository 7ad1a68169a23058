/**
 * @file ppiTransferFunction.h
 * @brief The transfer function as the core integrates it, VTK-free: a
 * piecewise-linear colour/attenuation function of the scalar, the nodes that
 * matter for splitting segments (key nodes), which cells those nodes cut, and
 * the frame in which scalars reach float32.
 */
#ifndef ppiTransferFunction_h
#define ppiTransferFunction_h

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ppi
{
/// How opacity becomes attenuation per unit length.
enum class Attenuation
{
  Linear,     ///< tau = opacity / unit distance (VTK's unstructured-grid mappers)
  Logarithmic ///< tau = -ln(1 - opacity) / unit distance (image volume rendering)
};

/// The attenuation per unit length of an opacity in [0, 1] (clamped) over
/// unitDistance: opacity / unitDistance (Linear) or -ln(1 - opacity) /
/// unitDistance (Logarithmic; opacity 1 gives +inf). The one home of the
/// conventions: transfer-function nodes and direct RGBA points use it.
double TauFromOpacity(double opacity, double unitDistance, Attenuation convention);

/// The largest attenuation the GPU is given (float); an infinite one becomes
/// this (exp(-tau D) is 0 either way for any D the GPU resolves).
constexpr double MaximumTau = 1e30;

/// Piecewise-linear transfer function: colour and attenuation (per world unit)
/// at sorted nodes, linear in between, clamped outside.
struct TransferFunction
{
  std::vector<double> Nodes;
  std::vector<std::array<double, 4>> Values; // r, g, b, tau
  std::array<double, 4> Evaluate(double s) const;
  /// The index of the interval holding s: j between nodes j-1 and j (0 below
  /// the first node, the number of nodes above the last).
  std::size_t Interval(double s) const;
  /// The linear function of interval j at s (clamped to the interval): both
  /// ends of a piece that lies in interval j are evaluated by its own line,
  /// so a value at a node is that interval's limit, whatever the rounding of
  /// s (a jump at a node, e.g. to an infinite attenuation, stays on its side).
  std::array<double, 4> EvaluateIn(std::size_t j, double s) const;
};

/// Tolerances of KeyNodes: how far the function may depart from a straight
/// line between two kept nodes, in colour and relative to the attenuation.
constexpr double KeyNodeColourTolerance = 1.0 / 2048.0;
constexpr double KeyNodeTauTolerance = 1e-3;

/// The nodes that matter for splitting: indices of a subset of tf's nodes
/// (the first and the last always) such that between two consecutive ones
/// the function departs from the straight line between them by at most
/// colourTolerance in r, g, b and by tauTolerance times the largest
/// attenuation involved in tau (nodes with an infinite attenuation are kept).
/// A colour map of 256 smooth nodes thus splits cells at a few of them.
std::vector<std::size_t> KeyNodes(const TransferFunction& tf,
  double colourTolerance = KeyNodeColourTolerance, double tauTolerance = KeyNodeTauTolerance);

/**
 * The affine frame in which scalars and node positions reach float32:
 * x' = (x - Shift) * Scale, chosen from the data's range so that the data lie
 * in [-1, 1] whatever their offset from zero and their magnitude. Computed
 * in double; values beyond +-Limit in the frame (nodes far outside the data,
 * where the function is constant across the data to within 1/Limit) are
 * clamped to it, which keeps them ordered and finite in float; NaN and
 * infinite values are left as they are.
 */
struct ScalarFrame
{
  double Shift = 0.0;
  double Scale = 1.0;
  static constexpr double Limit = 1e30;
  static ScalarFrame ForRange(double lo, double hi);
  double operator()(double x) const;
};

/**
 * The cut-cell rule, the one home of which nodes cut which cell. brackets
 * gets, for each of count values (values[i * stride]), the index of the
 * first node > the value and of the first node >= it (both 0 for a
 * non-finite value).
 */
void NodeBrackets(const std::vector<float>& nodes, const float* values, std::size_t count,
  std::size_t stride, std::vector<uint32_t>& brackets);

/**
 * Per cell, from its corners' brackets (tets: 4 value ids per cell) or, with
 * cellData, its own: cellNodes[2c] = the first node > its smallest value,
 * cellNodes[2c + 1] = the first node >= its largest. The nodes strictly inside
 * the cell's range are [cellNodes[2c], cellNodes[2c + 1]): the cell is cut
 * where the first is smaller. Cells with one value (cell data) or with a
 * non-finite corner (not drawn) are never cut. Returns whether any cell is.
 */
bool CellNodes(const uint32_t* tets, std::size_t ncells, bool cellData,
  const std::vector<uint32_t>& brackets, const float* values, std::size_t stride,
  std::vector<uint32_t>& cellNodes);
}

#endif
