// Checks the per-frame passes that run across threads (ppiParallel.h): the
// topological order's edge passes and ppi::OrderPieces give the same result
// on 1 thread and on 4 (bit for bit: each cell's own decisions, a serial
// Kahn), and the order is a visibility order: across every face of a convex
// jittered grid (280k cells, 9 blocks of the passes) the cell behind is drawn
// before the cell in front, the face's side of the eye evaluated in double.
// The same grid with nodes pushed through their neighbours (inverted cells,
// folded links: soft edges and their confidences) must also agree on 1 and 4
// threads, cycles included. Eyes outside the mesh, inside it, and a parallel
// projection.
#include "ppiJitteredGrid.h"
#include "ppiParallel.h"
#include "ppiSort.h"

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace
{
int failures = 0;

void Check(bool ok, const char* what, int view)
{
  if (!ok)
  {
    ++failures;
    std::printf("FAIL view %d: %s\n", view, what);
  }
}

struct Mesh
{
  std::vector<float> Points, Centroids, Planes;
  std::vector<uint32_t> Tets;
  std::vector<double> Spheres;
  std::vector<int32_t> Neighbors;
  ppi::DepthSorter Sorter;
  size_t Cells() const { return this->Tets.size() / 4; }
  void Finish()
  {
    ppi_test::CellGeometry(this->Points, this->Tets, this->Centroids, this->Planes, this->Spheres);
    ppi::TetNeighbors(this->Tets.data(), this->Cells(), this->Neighbors, this->Planes.data());
    this->Sorter.SetMesh(this->Points.data(), 4, this->Tets.data(), this->Spheres.data(),
      this->Neighbors.data(), this->Cells());
  }
  size_t Order(unsigned threads, const double eye[3], const double dir[3], bool perspective,
    std::vector<uint32_t>& order)
  {
    ppi::SetMaxThreads(threads);
    return this->Sorter.SortTopological(this->Points.data(), this->Tets.data(), this->Planes.data(),
      this->Neighbors.data(), this->Centroids.data(), this->Spheres.data(), this->Cells(), eye, dir,
      perspective, order);
  }
};

// faces whose cell behind is drawn after the cell in front (hard links only)
size_t Violations(const Mesh& mesh, const std::vector<uint32_t>& order, const double eye[3],
  const double dir[3], bool perspective)
{
  std::vector<size_t> rank(mesh.Cells());
  for (size_t r = 0; r < order.size(); ++r)
  {
    rank[order[r]] = r;
  }
  size_t bad = 0;
  for (size_t c = 0; c < mesh.Cells(); ++c)
  {
    for (int k = 0; k < 4; ++k)
    {
      const int32_t nb = mesh.Neighbors[4 * c + k];
      if (nb < 0)
      {
        continue;
      }
      const float* g = mesh.Planes.data() + 16 * c + 4 * k;
      const double side = perspective ? g[0] * eye[0] + g[1] * eye[1] + g[2] * eye[2] + g[3]
                                      : -(g[0] * dir[0] + g[1] * dir[1] + g[2] * dir[2]);
      // side < 0: the eye is on nb's side, nb in front of c: c first
      bad += side < 0 ? rank[c] > rank[nb] : (side > 0 && rank[c] < rank[nb]);
    }
  }
  return bad;
}
}

int main()
{
  std::mt19937 rng(16);
  Mesh grid;
  const int m = 37;
  ppi_test::JitteredGrid(m, rng, grid.Points, grid.Tets);
  Mesh folded;
  folded.Points = grid.Points;
  folded.Tets = grid.Tets;
  // push every 50th interior node most of a spacing along x: its cells invert
  for (int i = 1; i + 1 < m; i += 7)
    for (int j = 1; j + 1 < m; j += 7)
      for (int k = 1; k + 1 < m; k += 1)
        if ((i + j + k) % 50 == 0)
          folded.Points[4 * ((i * m + j) * m + k)] += 1.3f / (m - 1);
  grid.Finish();
  folded.Finish();
  std::printf("grid %zu cells (%s), folded %zu cells (%s)\n", grid.Cells(),
    grid.Sorter.MeshConvex() ? "convex" : "not convex", folded.Cells(),
    folded.Sorter.MeshConvex() ? "convex" : "not convex");
  Check(grid.Sorter.MeshConvex() && grid.Cells() > 8 * 32768, "a convex grid of over 8 blocks", -1);
  size_t foldedLinks = 0;
  for (int32_t code : folded.Neighbors)
  {
    foldedLinks += code < -1;
  }
  std::printf("folded links: %zu\n", foldedLinks);
  Check(foldedLinks > 0, "the folded grid has folded links", -1);

  const double views[][7] = {
    // eye xyz, direction xyz, perspective
    { 0.3, 0.4, 3.0, -0.1, -0.13, -1.0, 1 }, { -2.1, 0.7, -1.2, 0.8, -0.2, 0.5, 1 },
    { 0.05, -0.1, 0.02, 0.0, 0.0, -1.0, 1 }, // inside the mesh
    { 0.0, 0.0, 0.0, 0.3, -0.5, -0.8, 0 },   // parallel
  };
  int view = 0;
  for (const auto& v : views)
  {
    const double eye[3] = { v[0], v[1], v[2] }, dir[3] = { v[3], v[4], v[5] };
    const bool perspective = v[6] > 0;
    std::vector<uint32_t> one, four;
    const size_t c1 = grid.Order(1, eye, dir, perspective, one);
    const size_t c4 = grid.Order(4, eye, dir, perspective, four);
    const size_t bad = Violations(grid, four, eye, dir, perspective);
    std::printf("view %d: grid %zu cycles, %zu faces out of order; ", view, c4, bad);
    Check(one == four && c1 == c4, "grid: the same order on 1 and 4 threads", view);
    Check(one.size() == grid.Cells() && bad == 0, "grid: every face in order", view);
    const size_t f1 = folded.Order(1, eye, dir, perspective, one);
    const size_t f4 = folded.Order(4, eye, dir, perspective, four);
    std::printf("folded %zu cycles\n", f4);
    Check(one == four && f1 == f4, "folded: the same order and cycles on 1 and 4 threads", view);

    // the pieces of random cut cells, in this order
    std::vector<float> nodes = { 0.1f, 0.3f, 0.35f, 0.6f, 0.9f };
    std::vector<uint32_t> cellNodes(2 * grid.Cells());
    std::vector<double> scalarPlanes(4 * grid.Cells());
    std::uniform_int_distribution<uint32_t> node(0, 5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    size_t expected = 0;
    for (size_t c = 0; c < grid.Cells(); ++c)
    {
      uint32_t lo = node(rng), hi = node(rng);
      if (lo > hi)
      {
        std::swap(lo, hi);
      }
      cellNodes[2 * c] = lo;
      cellNodes[2 * c + 1] = hi;
      expected += lo < hi ? hi - lo + 1 : 1;
      for (int a = 0; a < 4; ++a)
      {
        scalarPlanes[4 * c + a] = u(rng);
      }
    }
    std::vector<uint32_t> p1, p4;
    ppi::SetMaxThreads(1);
    ppi::OrderPieces(
      four, cellNodes.data(), true, nodes, scalarPlanes.data(), eye, dir, perspective, p1);
    ppi::SetMaxThreads(4);
    ppi::OrderPieces(
      four, cellNodes.data(), true, nodes, scalarPlanes.data(), eye, dir, perspective, p4);
    Check(p1 == p4 && p4.size() == 2 * expected, "pieces: the same list on 1 and 4 threads", view);
    ++view;
  }
  ppi::SetMaxThreads(0);
  std::printf("%d failures\n", failures);
  return failures == 0 ? 0 : 1;
}
