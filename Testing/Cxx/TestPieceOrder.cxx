// Checks ppi::OrderPieces, the order in which the pieces of cells that
// transfer-function nodes cut are drawn: along every ray through a cell the
// pieces it meets must come back to front in the draw list. Random cells,
// scalars, nodes and eyes (perspective and parallel, eyes inside the node
// range and outside it); each ray is marched through the cell and the
// intervals it visits are compared with the list. Also: uncut cells and cells
// without split are one piece, their first interval. And ppi::KeyNodes, the
// nodes cells are split at: within tolerance of the full function at every
// node, kinks and infinite attenuations kept, straight runs merged.
#include "ppiSort.h"
#include "ppiTetra.h"
#include "ppiTransferFunction.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace
{
int failures = 0;

void Check(bool ok, const char* what, int trial)
{
  if (!ok)
  {
    ++failures;
    if (failures < 20)
    {
      std::printf("FAIL trial %d: %s\n", trial, what);
    }
  }
}

uint32_t Interval(const std::vector<float>& nodes, double s)
{
  return static_cast<uint32_t>(std::upper_bound(nodes.begin(), nodes.end(), s) - nodes.begin());
}
}

int main()
{
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int rays = 0, cutCells = 0;
  for (int trial = 0; trial < 400; ++trial)
  {
    // one random cell with random corner scalars in [0, 10]
    double q[4][3], g[16];
    do
    {
      for (auto& corner : q)
      {
        for (double& x : corner)
        {
          x = u(rng);
        }
      }
    } while (std::fabs(ppi::TetHalfSpaces(q, g)) < 0.05);
    std::vector<float> points, planes(g, g + 16);
    for (auto& corner : q)
    {
      points.insert(points.end(),
        { float(corner[0]), float(corner[1]), float(corner[2]), float(5.0 + 5.0 * u(rng)) });
    }
    const uint32_t tets[4] = { 0, 1, 2, 3 };
    std::vector<float> nodes;
    for (int k = 0, n = 1 + trial % 7; k < n; ++k)
    {
      nodes.push_back(float(5.0 + 5.0 * u(rng)));
    }
    std::sort(nodes.begin(), nodes.end());
    double lo = 1e30, hi = -1e30;
    for (int k = 0; k < 4; ++k)
    {
      lo = std::min(lo, double(points[4 * k + 3]));
      hi = std::max(hi, double(points[4 * k + 3]));
    }
    // the mapper's cut-cell rule (ppi::NodeBrackets, ppi::CellNodes), checked
    // against its definition: a node strictly inside the corners' range cuts the cell
    std::vector<uint32_t> brackets, cellNodesRule;
    ppi::NodeBrackets(nodes, points.data() + 3, 4, 4, brackets);
    const bool anyCut =
      ppi::CellNodes(tets, 1, false, brackets, points.data() + 3, 4, cellNodesRule);
    const uint32_t* cellNodes = cellNodesRule.data();
    const bool cut = cellNodes[0] < cellNodes[1];
    bool inside = false;
    for (float x : nodes)
    {
      inside = inside || (x > lo && x < hi);
    }
    Check(cut == inside && anyCut == cut,
      "a cell is cut exactly where a node lies inside its range", trial);
    Check(
      cellNodes[0] == Interval(nodes, lo), "the first interval holds the smallest corner", trial);
    Check(!cut ||
        (nodes[cellNodes[0]] > lo && nodes[cellNodes[1] - 1] < hi &&
          (cellNodes[1] == nodes.size() || nodes[cellNodes[1]] >= hi)),
      "the nodes inside are [first, last)", trial);
    std::vector<uint32_t> cellDataNodes;
    Check(!ppi::CellNodes(tets, 1, true, brackets, points.data() + 3, 4, cellDataNodes) &&
        cellDataNodes[0] == cellDataNodes[1],
      "one value per cell (cell data): never cut", trial);
    std::vector<float> nanCorner = points;
    nanCorner[4 * (trial % 4) + 3] = std::nanf("");
    ppi::NodeBrackets(nodes, nanCorner.data() + 3, 4, 4, brackets);
    std::vector<uint32_t> nanNodes;
    Check(!ppi::CellNodes(tets, 1, false, brackets, nanCorner.data() + 3, 4, nanNodes),
      "a cell with a non-finite corner (not drawn) is never cut", trial);
    cutCells += cut;

    // the eye: outside the cell, at distance 2..6, or (parallel) a direction
    const bool perspective = trial % 3 != 0;
    double eye[3], dir[3];
    const double r = 2.0 + 4.0 * (0.5 + 0.5 * u(rng));
    double norm = 0.0;
    for (double& x : dir)
    {
      x = u(rng);
      norm += x * x;
    }
    for (int c = 0; c < 3; ++c)
    {
      dir[c] /= std::sqrt(norm);
      eye[c] = -r * dir[c];
    }
    std::vector<uint32_t> order = { 0 }, pieces;
    std::vector<double> scalarPlanes;
    ppi::ScalarPlanes(planes.data(), points.data(), tets, 1, scalarPlanes);
    ppi::OrderPieces(
      order, cellNodes, false, nodes, scalarPlanes.data(), eye, dir, perspective, pieces);
    Check(pieces.size() == 2 && pieces[0] == 0 && pieces[1] == cellNodes[0],
      "without split: one piece, the first interval", trial);
    ppi::OrderPieces(
      order, cellNodes, true, nodes, scalarPlanes.data(), eye, dir, perspective, pieces);
    const size_t expected = cut ? cellNodes[1] - cellNodes[0] + 1 : 1;
    Check(pieces.size() == 2 * expected, "one piece per interval the cell spans", trial);
    std::vector<int> rank(nodes.size() + 1, -1);
    for (size_t k = 0; k < pieces.size() / 2; ++k)
    {
      const uint32_t j = pieces[2 * k + 1] & ~ppi::PieceClip;
      Check(pieces[2 * k] == 0 && j >= cellNodes[0] && j <= cellNodes[1] && rank[j] < 0,
        "pieces are the cell's intervals, once each", trial);
      Check((pieces[2 * k + 1] & ppi::PieceClip) == (cut ? ppi::PieceClip : 0u),
        "pieces of cut cells, and only those, are clipped", trial);
      if (j < rank.size())
      {
        rank[j] = static_cast<int>(k);
      }
    }
    // rays through random points of the cell: the intervals met, far to near,
    // must be drawn in that order
    for (int ray = 0; ray < 50; ++ray)
    {
      double w[4], sum = 0.0;
      for (double& x : w)
      {
        x = 0.5 + 0.5 * u(rng);
        sum += x;
      }
      double target[3] = { 0, 0, 0 };
      for (int k = 0; k < 4; ++k)
      {
        for (int c = 0; c < 3; ++c)
        {
          target[c] += w[k] / sum * q[k][c];
        }
      }
      double origin[3], step[3];
      for (int c = 0; c < 3; ++c)
      {
        origin[c] = perspective ? eye[c] : target[c] - 10.0 * dir[c];
        step[c] = (target[c] - origin[c]) * 2.0 / 4000.0; // march to twice the target's distance
      }
      int last = -1; // rank of the previous (farther) interval met
      for (int i = 4000; i >= 0; --i)
      {
        double x[3], b[4], s = 0.0;
        bool inside = true;
        for (int c = 0; c < 3; ++c)
        {
          x[c] = origin[c] + i * step[c];
        }
        for (int k = 0; k < 4; ++k)
        {
          b[k] = g[4 * k] * x[0] + g[4 * k + 1] * x[1] + g[4 * k + 2] * x[2] + g[4 * k + 3];
          inside = inside && b[k] >= 1e-9;
          s += b[k] * points[4 * k + 3];
        }
        if (!inside)
        {
          continue;
        }
        const uint32_t j = Interval(nodes, s);
        if (j < cellNodes[0] || j > cellNodes[1])
        {
          continue; // float rounding of a corner scalar at a node
        }
        const int k = rank[j];
        Check(k >= 0 && k >= last, "a ray meets a piece drawn before one behind it", trial);
        last = k;
      }
      ++rays;
    }
  }
  std::printf("%d cells (%d cut), %d rays: %d failures\n", 400, cutCells, rays, failures);

  // key nodes of random functions: smooth runs, kinks, straight runs, infinite attenuation
  const double colourTolerance = ppi::KeyNodeColourTolerance;
  const double tauTolerance = ppi::KeyNodeTauTolerance;
  size_t before = 0, after = 0;
  for (int trial = 0; trial < 200; ++trial)
  {
    ppi::TransferFunction tf;
    const int n = 2 + trial % 300;
    const double bend = trial % 4 == 0 ? 0.0 : 1.0; // 0: every channel straight
    for (int i = 0; i < n; ++i)
    {
      const double t = double(i) / (n - 1);
      tf.Nodes.push_back(37.0 + 240.0 * t);
      tf.Values.push_back(
        { 0.2 + 0.7 * bend * t * t, 0.1 + 0.8 * t, 0.3 + 0.3 * bend * std::cos(3 * t),
          (trial % 5 == 1 && i == n / 2) ? HUGE_VAL : 5.0 * (1.0 + bend * std::sin(2 * t)) });
    }
    const int kink = trial % 3 == 0 && n > 4 ? n / 3 : -1;
    if (kink >= 0)
    {
      tf.Values[kink][1] += 0.01; // a bend of 0.01 at one node
    }
    const std::vector<size_t> kept = ppi::KeyNodes(tf);
    before += n;
    after += kept.size();
    Check(!kept.empty() && kept.front() == 0 && kept.back() == size_t(n - 1),
      "key nodes keep the first and the last", trial);
    Check(std::is_sorted(kept.begin(), kept.end()), "key nodes in order", trial);
    Check(kink < 0 || std::find(kept.begin(), kept.end(), size_t(kink)) != kept.end(),
      "a bend of 0.01 is kept", trial);
    if (bend == 0.0 && trial % 5 != 1)
    {
      Check(
        kept.size() <= size_t(2 + (n - 1) / 64) + (kink >= 0 ? 3 : 0), // a bump: its neighbours too
        "straight runs are merged (at most 64 intervals at a time)", trial);
    }
    ppi::TransferFunction reduced;
    for (const size_t k : kept)
    {
      reduced.Nodes.push_back(tf.Nodes[k]);
      reduced.Values.push_back(tf.Values[k]);
    }
    for (int i = 0; i < n; ++i)
    {
      const auto full = tf.Values[i];
      const auto approx = reduced.Evaluate(tf.Nodes[i]);
      bool ok = true;
      for (int c = 0; c < 3; ++c)
      {
        ok = ok && std::fabs(full[c] - approx[c]) <= colourTolerance * (1 + 1e-12);
      }
      ok = ok &&
        (std::isinf(full[3]) ? std::isinf(approx[3])
                             : std::fabs(full[3] - approx[3]) <= tauTolerance * 10.0 + 1e-12);
      Check(ok, "the reduced function is within tolerance at every node", trial);
    }
  }
  std::printf(
    "key nodes: %zu of %zu kept over 200 functions; %d failures in all\n", after, before, failures);
  return failures == 0 ? 0 : 1;
}
