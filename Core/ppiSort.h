/**
 * @file ppiSort.h
 * @brief Back-to-front ordering of cells by centroid depth, VTK-free: an LSD
 * radix sort on 32-bit keys (linear in the number of cells, no allocation
 * once the buffers have grown).
 */
#ifndef ppiSort_h
#define ppiSort_h

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ppi
{
/**
 * The cell across each face (face k opposite corner k) of each tetrahedron,
 * -1 on the boundary (or where more than two cells share a face). With
 * planes (16 floats per cell, the barycentric half-spaces): -2 - m where the
 * two cells (this one and m) lie on the same side of their shared face (one is
 * inverted: they overlap, and the face says nothing of their order).
 */
void TetNeighbors(
  const uint32_t* tets, size_t n, std::vector<int32_t>& neighbors, const float* planes = nullptr);

class DepthSorter
{
public:
  /**
   * Fills order with the cell indices 0..n-1, farthest first. centroids: xyz
   * per cell. perspective: depth = squared distance to eye; otherwise depth =
   * dot(centroid, direction) with direction pointing away from the viewer.
   */
  void Sort(const float* centroids, size_t n, const double eye[3], const double direction[3],
    bool perspective, std::vector<uint32_t>& order);

  /**
   * The same with power distances: spheres holds xyz = circumcentre, w =
   * |c|^2 - r^2 (the power of the origin; stays moderate for the huge spheres
   * of slivers) per cell, in double; depth = |eye|^2 - 2 eye.c + w
   * = |c - eye|^2 - r^2 (perspective) or dot(c, direction) (parallel). For a Delaunay mesh this
   * order is a correct visibility order (Edelsbrunner 1989); for other meshes it is a heuristic
   * that, unlike the centroid, accounts for cell size. Ties (cospherical
   * cells) keep the centroid order.
   */
  void SortPower(const double* spheres, const float* centroids, size_t n, const double eye[3],
    const double direction[3], bool perspective, std::vector<uint32_t>& order);

  /**
   * Visibility order constrained by face adjacency (MPVO, Williams 1992): a
   * cell is drawn only after every neighbour behind it, seen through the
   * shared face, and (non-convex meshes, see SetMesh) after every cell whose
   * boundary face a ray re-enters the mesh through behind one it left
   * through. Among the cells free to go next, the first in the priority order
   * goes first: SortPower's on a non-convex Delaunay mesh (a correct
   * visibility order of its own, so right also where nothing else decides),
   * Sort's (centroids) otherwise. Cells folded over each other (inverted:
   * TetNeighbors) are linked by soft edges, in the order the reference
   * composites them on the ray through their shared face's centroid
   * (segments ending at the face: the shorter one nearer it). Exact where
   * the relation is acyclic and cells do not overlap. Where the order is stuck,
   * the cycle is walked: its least sure soft edge (the two segments' lengths
   * nearest alike) gives way if it has one, otherwise
   * its farthest cell in priority order goes (and counts as a cycle broken). points: xyz of
   * each point, as far apart as SetMesh was told (4 floats if it was not called); tets: 4
   * point ids per cell; planes: 16 floats per cell, the barycentric half-spaces beta_k(x) =
   * dot(xyz, x) + w of its corners (face k is opposite corner k); neighbors: 4 per cell
   * (TetNeighbors); centroids and spheres as Sort and SortPower take them. Which side of a
   * shared face the eye is on is computed from the points, the same bits for both cells
   * (FaceSide), so that one pass over the cells gives both what each cell has in front and what
   * it waits for. Returns the number of cycles that had to be broken.
   */
  size_t SortTopological(const float* points, const uint32_t* tets, const float* planes,
    const int32_t* neighbors, const float* centroids, const double* spheres, size_t n,
    const double eye[3], const double direction[3], bool perspective, std::vector<uint32_t>& order);

  /**
   * Once per mesh, before SortTopological (neighbors from TetNeighbors with
   * planes; points: xyz of each point, `stride` floats apart):
   * - whether the mesh is Delaunay (every face link locally Delaunay, within
   *   1e-5 of the circumradius squared, and no cell inverted): if it is and
   *   is not convex, its priority is the power distance, otherwise the
   *   centroid's distance (on a convex mesh adjacency decides all but cycles);
   * - the boundary faces (those whose neighbour is -1, and the faces of
   *   folded links: both cells lie on one side, nothing on the other) and whether the
   *   boundary is convex (one closed surface, convex at every edge). Where it
   *   is not, a ray can leave the mesh and enter it again, and SortTopological
   *   also orders the runs: for every face that rays leave a cell A through
   *   and face behind it that they enter a cell B through, overlapping on the
   *   screen, B is drawn before A (each frame, the faces binned on the
   *   screen; perspective: their parts in front of the eye). With the
   *   adjacency links that orders the cells along every ray, whatever the
   *   runs it makes through the mesh (XMPVO orders the boundary's fragments
   *   per pixel to the same end). A frame whose boundary faces overlap too
   *   deep on the screen (more than 64 candidate pairs per cell: a mesh
   *   riddled with holes) is ordered without.
   */
  void SetMesh(const float* points, size_t stride, const uint32_t* tets, const double* spheres,
    const int32_t* neighbors, size_t n);
  /// Whether the last SortTopological ordered a non-convex mesh without its boundary pairs
  /// (its boundary faces overlapped too deep on the screen): the runs a ray makes are then
  /// ordered by the priority alone.
  bool LastPairsGivenUp() const { return this->PairsGivenUp; }
  /// What SetMesh found.
  bool MeshConvex() const { return this->BoundaryCells == 0; }
  bool MeshDelaunay() const { return this->Delaunay; }

  /// Bytes held by the sorter's work buffers.
  size_t MemoryBytes() const;

private:
  void RadixSort(std::vector<uint32_t>& order);
  bool BoundaryPairs(const float* planes, size_t n, const double eye[3], const double direction[3],
    bool perspective, bool foldedFaces);
  std::vector<uint32_t> Priority, Rank, Heap;
  // per mesh: boundary faces (4 * cell + face) and their corners (9 floats each)
  std::vector<uint32_t> BoundarySlots;
  std::vector<float> BoundaryCorners;
  std::vector<bool> BoundaryFolded; // a folded link's face (a boundary face of both its cells)
  size_t BoundaryCells = 0;         // the mesh SetMesh saw, if its boundary is not convex
  size_t MeshCells = 0;             // the mesh SetMesh saw
  bool Delaunay = false;
  bool Folded = false; // some cells are folded over their neighbours (TetNeighbors)
  bool PairsGivenUp = false; // the last SortTopological's (LastPairsGivenUp)
  // per view: projected boundary faces, their bins, and the pairs' cells:
  // cell c is drawn before After[AfterStart[c]..AfterStart[c + 1])
  struct Flat // a face on the screen: up to 4 corners (perspective: its part in front of the eye)
  {
    double XY[8];
    int Count;
    double Box[4];    // x0, y0, x1, y1
    double Near, Far; // its depths along the direction of view
  };
  static bool Overlaps(const Flat& a, const Flat& b);
  static double Overlap(const Flat& a, const Flat& b, double point[2]);
  static double Area(const Flat& a);
  std::vector<Flat> Projected;
  struct Binned
  {
    float Box[4]; // x0, y0, x1, y1 on the screen
    float Far;    // the largest depth
    uint32_t Face;
  };
  std::vector<Binned> BinFaces;
  std::vector<uint32_t> Entry, Exit, BinStart, Stamp, Pairs, AfterStart, After;
  std::vector<uint32_t> Alternative; // SortTopological's first order while it tries another
  // a pair through a folded face (After, Pairs: the later cell's id with this
  // bit) gives way in a cycle without a folded link; given way: DroppedPair
  static constexpr uint32_t SoftPair = 0x80000000u, DroppedPair = 0xffffffffu;
  size_t PairEdge(uint32_t b, uint32_t a) const; // the index in After of pair b -> a, or SIZE_MAX
  std::vector<int32_t> InDegree;
  size_t SortPlain(const int32_t* neighbors, const float* centroids, size_t n, const double eye[3],
    const double direction[3], bool perspective, std::vector<uint32_t>& order);
  // a cycle's walk (DropFoldedEdge): the pairs reversed, the cells met, the steps
  bool DropFoldedEdge(
    const int32_t* neighbors, bool pairs, uint32_t start, size_t n, uint32_t& farthest);
  std::vector<uint32_t> BeforeStart, Before, Cursor, Walked;
  uint32_t Walk = 0;
  struct Step
  {
    uint32_t From;
    int32_t Face; // From's face towards To; -1: a boundary pair
    uint32_t To;
  };
  std::vector<Step> Path;
  // per mesh: the folded links (slots, sorted) and their faces' centroids;
  // per frame: how sure each one's order is (the two segments' relative difference)
  std::vector<uint32_t> FoldedSlots;
  std::vector<double> FoldedCentroids;
  std::vector<float> FoldedConfidence;
  size_t FoldedIndex(size_t slot) const;
  // whether m is in front of c (folded over c's face k); sure: how sure (FoldedConfidence)
  bool FoldedFront(const float* planes, const int32_t* neighbors, size_t c, int k, uint32_t m,
    const double eye[3], const double direction[3], bool perspective, double side,
    float* sure) const;
  std::vector<uint8_t> Behind; // per cell: bit k set if the neighbour across face k is in front
  std::vector<uint8_t> NeighborFaces; // per mesh, per face: its index in the neighbour across it
  // per mesh, per cell: bit k set where the cell's barycentric coordinate across face k has the
  // sign opposite to FaceSide's; whether every face link has one cell of each sign (then a cell
  // knows what its neighbours decide of their shared faces without reading them)
  void SetFaceSigns(const float* points, const uint32_t* tets, const int32_t* neighbors, size_t n);
  std::vector<uint8_t> FaceSigns;
  bool FaceSignsOpposite = false;
  // per mesh: each face two cells share (not folded) once, as the lower
  // cell's slot (SharedFaces), and each slot's index in that list (CellFaces);
  // per frame the sign of each one's FaceSide (SharedSides): each shared
  // face's side of the eye is found once, not by both its cells
  std::vector<uint32_t> SharedFaces, CellFaces;
  std::vector<int8_t> SharedSides;
  size_t Stride = 4; // SetMesh's points stride
  std::vector<uint32_t> Keys, KeysTmp, OrderTmp, OrderTmp2;
};

/// Flag of a piece that is clipped to its interval (a cell that nodes cut).
constexpr uint32_t PieceClip = 0x80000000u;

/**
 * What to draw, back to front, for cells in visibility order: pairs (cell,
 * interval), where interval j lies between the transfer function's nodes j-1
 * and j (0: below the first, nodes: above the last), over which colour and
 * attenuation are linear in the scalar. cellNodes: per cell, the first node >
 * its smallest corner scalar and the first node >= its largest; the cell is
 * cut where the first is smaller. An uncut cell, or any cell without split, is
 * one pair with its first interval. With split, a cut cell becomes one piece
 * per interval it spans, flagged PieceClip: the scalar s is linear, so along
 * every ray it is monotonic, increasing where it exceeds its value at the eye
 * (perspective; parallel: where it grows along the view direction). The
 * intervals above that value go first, highest first, then those below,
 * lowest first, then the one holding it, which every ray through the cell
 * meets first. scalarPlanes: each cell's scalar as a plane (ScalarPlanes).
 */
void OrderPieces(const std::vector<uint32_t>& order, const uint32_t* cellNodes, bool split,
  const std::vector<float>& nodes, const double* scalarPlanes, const double eye[3],
  const double direction[3], bool perspective, std::vector<uint32_t>& pieces);

/**
 * Each cell's (linear) point scalar as a plane, s(x) = dot(xyz, x) + w, 4
 * doubles per cell: the sum of its corners' scalars times their barycentric
 * half-spaces. planes: 16 floats per cell; points: xyz and scalar per point;
 * tets: 4 point ids per cell.
 */
void ScalarPlanes(const float* planes, const float* points, const uint32_t* tets, size_t n,
  std::vector<double>& out);
}

#endif
