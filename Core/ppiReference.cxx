#include "ppiReference.h"

#include "ppiPsi.h"
#include "ppiTetra.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

namespace ppi
{
void CompositeLayer(const double rgb[3], double alpha, double rgba[4])
{
  const double transparency = 1.0 - rgba[3];
  for (int c = 0; c < 3; ++c)
  {
    rgba[c] += transparency * alpha * rgb[c];
  }
  rgba[3] += transparency * alpha;
}

void CompositeSegment(const TransferFunction& tf, double sF, double sB, double D, double rgba[4],
  const Isosurfaces* surfaces, const double normal[3], const double toEye[3])
{
  if (!(D > 0) || rgba[3] >= 1.0)
  {
    return;
  }
  // piece boundaries in segment parameter lambda in [0, 1]; an isosurface's
  // boundary carries its index (the layer composited there), a node's -1
  std::vector<std::pair<double, int>> cuts = { { 0.0, -1 }, { 1.0, -1 } };
  if (sF != sB)
  {
    const double lo = std::min(sF, sB), hi = std::max(sF, sB);
    for (double node : tf.Nodes)
    {
      if (node > lo && node < hi)
      {
        cuts.emplace_back((node - sF) / (sB - sF), -1);
      }
    }
    for (size_t i = 0; surfaces && i < surfaces->Values.size(); ++i)
    {
      const double value = surfaces->Values[i];
      if (value > lo && value < hi)
      {
        cuts.emplace_back((value - sF) / (sB - sF), static_cast<int>(i));
      }
    }
  }
  std::sort(cuts.begin(), cuts.end());
  const bool volume = !surfaces || !surfaces->SurfacesOnly;
  double s0 = sF;
  for (size_t k = 1; k < cuts.size(); ++k)
  {
    const double s1 = k + 1 == cuts.size() ? sB : sF + cuts[k].first * (sB - sF);
    if (volume)
    {
      // both ends by the line of the interval the piece lies in (its middle's)
      const size_t j = tf.Interval(0.5 * (s0 + s1));
      const std::array<double, 4> front = tf.EvaluateIn(j, s0);
      const std::array<double, 4> back = tf.EvaluateIn(j, s1);
      CompositeLinear(front, back, D * (cuts[k].first - cuts[k - 1].first), rgba);
    }
    if (cuts[k].second >= 0)
    {
      // the surface layer where the piece ends
      const std::array<double, 4>& surface = surfaces->Colours[cuts[k].second];
      std::array<double, 3> rgb = { { surface[0], surface[1], surface[2] } };
      if (surfaces->Lighting.Enabled && normal && toEye)
      {
        rgb = ShadeSurface(surfaces->Lighting, rgb, normal, toEye);
      }
      CompositeLayer(rgb.data(), surface[3], rgba);
    }
    s0 = s1;
  }
}

void CompositeLinear(
  const std::array<double, 4>& front, const std::array<double, 4>& back, double D, double rgba[4])
{
  if (!(D > 0) || rgba[3] >= 1.0)
  {
    return;
  }
  const double transparency = 1.0 - rgba[3];
  Segment seg{ 0, 0 };
  for (int c = 0; c < 3; ++c)
  {
    seg = IntegrateSegment(front[3], back[3], D, front[c], back[c]);
    rgba[c] += transparency * seg.Color;
  }
  rgba[3] += transparency * seg.Alpha;
}

void CompositeSegment2(const TransferFunction& colour, const TransferFunction& opacity, double cF,
  double cB, double oF, double oB, double D, double rgba[4])
{
  if (!(D > 0) || rgba[3] >= 1.0)
  {
    return;
  }
  // the parts' bounds in segment parameter lambda in [0, 1]: where either
  // scalar crosses one of its function's nodes
  std::vector<double> cuts = { 0.0, 1.0 };
  const auto crossings = [&cuts](const TransferFunction& tf, double front, double back)
  {
    const double lo = std::min(front, back), hi = std::max(front, back);
    for (size_t i = 0; front != back && i < tf.Nodes.size(); ++i)
    {
      if (tf.Nodes[i] > lo && tf.Nodes[i] < hi)
      {
        cuts.push_back((tf.Nodes[i] - front) / (back - front));
      }
    }
  };
  crossings(colour, cF, cB);
  crossings(opacity, oF, oB);
  std::sort(cuts.begin(), cuts.end());
  // a function's value at both ends of a part, by the line of the interval
  // the part lies in (its middle's), the scalar exact at the segment's ends
  const auto ends = [](const TransferFunction& tf, double front, double back, double l0, double l1,
                      std::array<double, 4>& v0, std::array<double, 4>& v1)
  {
    const double s0 = l0 == 0.0 ? front : front + l0 * (back - front);
    const double s1 = l1 == 1.0 ? back : front + l1 * (back - front);
    const size_t j = tf.Interval(0.5 * (s0 + s1));
    v0 = tf.EvaluateIn(j, s0);
    v1 = tf.EvaluateIn(j, s1);
  };
  for (size_t k = 1; k < cuts.size(); ++k)
  {
    std::array<double, 4> c0, c1, o0, o1;
    ends(colour, cF, cB, cuts[k - 1], cuts[k], c0, c1);
    ends(opacity, oF, oB, cuts[k - 1], cuts[k], o0, o1);
    const std::array<double, 4> front = { c0[0], c0[1], c0[2], o0[3] };
    const std::array<double, 4> back = { c1[0], c1[1], c1[2], o1[3] };
    CompositeLinear(front, back, D * (cuts[k] - cuts[k - 1]), rgba);
  }
}

namespace
{
struct Hit
{
  int64_t Pixel;
  double TIn, TOut, SIn, SOut;
  int64_t Tet;
  std::array<double, 4> VIn, VOut; // Mesh::Values at entry and exit (dependent layouts)
  bool operator<(const Hit& o) const
  {
    // along the ray by midpoint: the entry order wherever segments are apart
    // (every ray through a valid mesh), and a defined one where inverted
    // cells overlap (ppi::TetNeighbors)
    return this->Pixel != o.Pixel ? this->Pixel < o.Pixel : this->TIn + this->TOut < o.TIn + o.TOut;
  }
};

void Invert4(const double m[16], double inv[16])
{
  // Gauss-Jordan with partial pivoting
  double a[4][8];
  for (int i = 0; i < 4; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      a[i][j] = m[4 * i + j];
      a[i][j + 4] = i == j ? 1.0 : 0.0;
    }
  }
  for (int c = 0; c < 4; ++c)
  {
    int p = c;
    for (int r = c + 1; r < 4; ++r)
    {
      if (std::abs(a[r][c]) > std::abs(a[p][c]))
      {
        p = r;
      }
    }
    std::swap(a[c], a[p]);
    const double d = a[c][c];
    for (int j = 0; j < 8; ++j)
    {
      a[c][j] /= d;
    }
    for (int r = 0; r < 4; ++r)
    {
      if (r != c)
      {
        const double f = a[r][c];
        for (int j = 0; j < 8; ++j)
        {
          a[r][j] -= f * a[c][j];
        }
      }
    }
  }
  for (int i = 0; i < 4; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      inv[4 * i + j] = a[i][j + 4];
    }
  }
}

void Transform(const double m[16], const double p[4], double out[4])
{
  for (int i = 0; i < 4; ++i)
  {
    out[i] = m[4 * i] * p[0] + m[4 * i + 1] * p[1] + m[4 * i + 2] * p[2] + m[4 * i + 3] * p[3];
  }
}
}

void RenderExact(const Mesh& mesh, const TransferFunction& tf, const View& view,
  std::vector<float>& rgba, int threads, const Isosurfaces* surfaces,
  const TransferFunction* opacity)
{
  const Layout layout = mesh.Components;
  const int nvalues = layout == Layout::RGBTau ? 4 : (layout == Layout::ColourOpacity ? 1 : 0);
  if (layout != Layout::Scalar)
  {
    surfaces = nullptr; // isosurfaces are of the one scalar
  }
  if (layout == Layout::ColourOpacity && !opacity)
  {
    rgba.assign(static_cast<size_t>(std::max(0, view.Width)) * std::max(0, view.Height) * 4, 0.0f);
    return;
  }
  const int W = view.Width, H = view.Height;
  rgba.assign(static_cast<size_t>(W) * H * 4, 0.0f);
  if (W <= 0 || H <= 0 || mesh.NumberOfTets <= 0)
  {
    return;
  }
  double clipToWorld[16];
  Invert4(view.WorldToClip, clipToWorld);
  // the eye: clip (0, 0, 1, 0), a point (perspective) or a direction (parallel)
  double eye[4];
  {
    const double e[4] = { 0, 0, 1, 0 };
    Transform(clipToWorld, e, eye);
  }
  const bool perspective =
    std::abs(eye[3]) > 1e-12 * (std::abs(eye[0]) + std::abs(eye[1]) + std::abs(eye[2]));

  // Per tetrahedron: barycentric half-spaces beta_k(x) = G_k . x + G_k[3],
  // and its pixel bounding box.
  const int64_t nt = mesh.NumberOfTets;
  std::vector<std::array<double, 16>> planes(nt);
  std::vector<std::array<int, 4>> boxes(nt); // i0, i1, j0, j1 (inclusive), empty if i0 > i1
  for (int64_t t = 0; t < nt; ++t)
  {
    const int64_t* ids = mesh.Tets + 4 * t;
    const double* p[4];
    for (int k = 0; k < 4; ++k)
    {
      p[k] = mesh.Points + 3 * ids[k];
    }
    double corners[4][3];
    for (int k = 0; k < 4; ++k)
    {
      for (int c = 0; c < 3; ++c)
      {
        corners[k][c] = p[k][c];
      }
    }
    std::array<int, 4>& box = boxes[t];
    box = { 1, 0, 1, 0 };
    std::array<double, 16>& g = planes[t];
    if (TetHalfSpaces(corners, g.data()) == 0.0)
    {
      continue; // zero volume: contributes nothing
    }
    bool finiteField = true;
    if (mesh.CellScalars)
    {
      finiteField = layout == Layout::RGBTau || std::isfinite(mesh.Scalars[t]);
      for (int c = 0; c < nvalues; ++c)
      {
        finiteField = finiteField && std::isfinite(mesh.Values[nvalues * t + c]);
      }
    }
    for (int k = 0; k < 4 && !mesh.CellScalars; ++k)
    {
      finiteField =
        finiteField && (layout == Layout::RGBTau || std::isfinite(mesh.Scalars[ids[k]]));
      for (int c = 0; c < nvalues; ++c)
      {
        finiteField = finiteField && std::isfinite(mesh.Values[nvalues * ids[k] + c]);
      }
    }
    if (!finiteField)
    {
      continue; // NaN or infinite scalars: not rendered (as the mapper does)
    }
    double lo[2] = { 1e300, 1e300 }, hi[2] = { -1e300, -1e300 };
    bool behind = false;
    for (int k = 0; k < 4; ++k)
    {
      const double q[4] = { p[k][0], p[k][1], p[k][2], 1.0 };
      double c[4];
      Transform(view.WorldToClip, q, c);
      if (!(c[3] > 0))
      {
        behind = true;
        break;
      }
      for (int a = 0; a < 2; ++a)
      {
        lo[a] = std::min(lo[a], c[a] / c[3]);
        hi[a] = std::max(hi[a], c[a] / c[3]);
      }
    }
    if (behind)
    {
      box = { 0, W - 1, 0, H - 1 };
    }
    else
    {
      box[0] = std::max(0, static_cast<int>(std::ceil((lo[0] + 1) * 0.5 * W - 0.5 - 1e-9)));
      box[1] = std::min(W - 1, static_cast<int>(std::floor((hi[0] + 1) * 0.5 * W - 0.5 + 1e-9)));
      box[2] = std::max(0, static_cast<int>(std::ceil((lo[1] + 1) * 0.5 * H - 0.5 - 1e-9)));
      box[3] = std::min(H - 1, static_cast<int>(std::floor((hi[1] + 1) * 0.5 * H - 0.5 + 1e-9)));
    }
  }

  // Where opaque geometry ends each ray (ray parameter, 1 = far plane).
  std::vector<double> tLimit(static_cast<size_t>(W) * H, 1.0);
  if (view.Depth)
  {
    for (int j = 0; j < H; ++j)
    {
      for (int i = 0; i < W; ++i)
      {
        const double depth = view.Depth[static_cast<size_t>(j) * W + i];
        if (!(depth < 1.0))
        {
          continue;
        }
        const double x = 2.0 * (i + 0.5) / W - 1.0, y = 2.0 * (j + 0.5) / H - 1.0;
        const double n4[4] = { x, y, -1.0, 1.0 }, f4[4] = { x, y, 1.0, 1.0 },
                     s4[4] = { x, y, 2.0 * depth - 1.0, 1.0 };
        double nw[4], fw[4], sw[4];
        Transform(clipToWorld, n4, nw);
        Transform(clipToWorld, f4, fw);
        Transform(clipToWorld, s4, sw);
        double num = 0, den = 0;
        for (int c = 0; c < 3; ++c)
        {
          const double d = fw[c] / fw[3] - nw[c] / nw[3];
          num += (sw[c] / sw[3] - nw[c] / nw[3]) * d;
          den += d * d;
        }
        tLimit[static_cast<size_t>(j) * W + i] = std::max(0.0, num / den);
      }
    }
  }

  // Bin tetrahedra into bands of rows, then integrate bands in parallel.
  const int band = 8;
  const int nbands = (H + band - 1) / band;
  std::vector<std::vector<int64_t>> bins(nbands);
  for (int64_t t = 0; t < nt; ++t)
  {
    const std::array<int, 4>& b = boxes[t];
    if (b[0] > b[1] || b[2] > b[3])
    {
      continue;
    }
    for (int k = b[2] / band; k <= b[3] / band; ++k)
    {
      bins[k].push_back(t);
    }
  }

  std::atomic<int> next(0);
  auto worker = [&]()
  {
    std::vector<Hit> hits;
    std::vector<std::pair<double, int>> layerHits;
    for (int k = next++; k < nbands; k = next++)
    {
      hits.clear();
      const int j0 = k * band, j1 = std::min(H, j0 + band) - 1;
      for (int64_t t : bins[k])
      {
        const std::array<int, 4>& b = boxes[t];
        const std::array<double, 16>& g = planes[t];
        const int64_t* ids = mesh.Tets + 4 * t;
        for (int j = std::max(j0, b[2]); j <= std::min(j1, b[3]); ++j)
        {
          for (int i = b[0]; i <= b[1]; ++i)
          {
            const double x = 2.0 * (i + 0.5) / W - 1.0, y = 2.0 * (j + 0.5) / H - 1.0;
            const double n4[4] = { x, y, -1.0, 1.0 }, f4[4] = { x, y, 1.0, 1.0 };
            double nw[4], fw[4];
            Transform(clipToWorld, n4, nw);
            Transform(clipToWorld, f4, fw);
            double o[3], d[3];
            for (int c = 0; c < 3; ++c)
            {
              o[c] = nw[c] / nw[3];
              d[c] = fw[c] / fw[3] - o[c];
            }
            double tin = 0.0, tout = tLimit[static_cast<size_t>(j) * W + i];
            double A[4] = { 0, 0, 0, 0 }, B[4] = { 0, 0, 0, 0 };
            for (int q = 0; q < 4 && tin < tout; ++q)
            {
              const double* gq = &g[4 * q];
              A[q] = gq[0] * o[0] + gq[1] * o[1] + gq[2] * o[2] + gq[3];
              B[q] = gq[0] * d[0] + gq[1] * d[1] + gq[2] * d[2];
              // a ray (numerically) in the face plane: a face shared by two
              // cells must count once, for the cell whose gradient of beta_q is
              // lexicographically positive (the GPU's rasteriser picks one too)
              const double gn = std::abs(gq[0]) + std::abs(gq[1]) + std::abs(gq[2]);
              const double on = std::abs(o[0]) + std::abs(o[1]) + std::abs(o[2]);
              const double dn = std::abs(d[0]) + std::abs(d[1]) + std::abs(d[2]);
              const double tolB = 1e-12 * gn * dn, tolA = 1e-12 * (gn * on + std::abs(gq[3]));
              if (std::abs(B[q]) <= tolB)
              {
                const bool positive =
                  gq[0] > 0 || (gq[0] == 0 && (gq[1] > 0 || (gq[1] == 0 && gq[2] > 0)));
                if (A[q] < -tolA || (A[q] <= tolA && !positive))
                {
                  tout = -1.0;
                }
              }
              else if (B[q] > 0)
              {
                tin = std::max(tin, -A[q] / B[q]);
              }
              else
              {
                tout = std::min(tout, -A[q] / B[q]);
              }
            }
            if (!(tout > tin))
            {
              continue;
            }
            double sIn = 0, sOut = 0;
            std::array<double, 4> vIn = { 0, 0, 0, 0 }, vOut = { 0, 0, 0, 0 };
            if (mesh.CellScalars)
            {
              // constant in the cell: colour and attenuation too
              sIn = sOut = layout == Layout::RGBTau ? 0.0 : mesh.Scalars[t];
              for (int c = 0; c < nvalues; ++c)
              {
                vIn[c] = vOut[c] = mesh.Values[nvalues * t + c];
              }
            }
            else
            {
              for (int q = 0; q < 4; ++q)
              {
                const double s = layout == Layout::RGBTau ? 0.0 : mesh.Scalars[ids[q]];
                sIn += s * (A[q] + tin * B[q]);
                sOut += s * (A[q] + tout * B[q]);
                for (int c = 0; c < nvalues; ++c)
                {
                  const double v = mesh.Values[nvalues * ids[q] + c];
                  vIn[c] += v * (A[q] + tin * B[q]);
                  vOut[c] += v * (A[q] + tout * B[q]);
                }
              }
            }
            hits.push_back({ static_cast<int64_t>(j) * W + i, tin, tout, sIn, sOut, t, vIn, vOut });
          }
        }
      }
      std::sort(hits.begin(), hits.end());
      for (size_t h = 0; h < hits.size();)
      {
        const int64_t pixel = hits[h].Pixel;
        const int i = static_cast<int>(pixel % W), j = static_cast<int>(pixel / W);
        const double x = 2.0 * (i + 0.5) / W - 1.0, y = 2.0 * (j + 0.5) / H - 1.0;
        const double n4[4] = { x, y, -1.0, 1.0 }, f4[4] = { x, y, 1.0, 1.0 };
        double nw[4], fw[4];
        Transform(clipToWorld, n4, nw);
        Transform(clipToWorld, f4, fw);
        double len = 0, toEye[3];
        for (int c = 0; c < 3; ++c)
        {
          toEye[c] = nw[c] / nw[3] - fw[c] / fw[3];
          len += toEye[c] * toEye[c];
        }
        len = std::sqrt(len);
        for (double& c : toEye)
        {
          c /= len;
        }
        double acc[4] = { 0, 0, 0, 0 };
        // translucent layers on this ray, front to back (ray parameter, index)
        std::vector<std::pair<double, int>>& layers = layerHits; // no allocation per pixel
        layers.clear();
        for (int l = 0; l < view.NumberOfLayers; ++l)
        {
          const double* g = view.Layers[l].Plane;
          double at = g[3], rate = 0;
          for (int c = 0; c < 3; ++c)
          {
            at += g[c] * nw[c] / nw[3];
            rate += g[c] * (fw[c] / fw[3] - nw[c] / nw[3]);
          }
          const double t = rate != 0 ? -at / rate : -1.0;
          if (t >= 0 && t < tLimit[static_cast<size_t>(pixel)])
          {
            layers.emplace_back(t, l);
          }
        }
        std::sort(layers.begin(), layers.end());
        size_t nextLayer = 0;
        auto compositeLayer = [&](int l)
        { CompositeLayer(view.Layers[l].Colour, view.Layers[l].Opacity, acc); };
        for (; h < hits.size() && hits[h].Pixel == pixel; ++h)
        {
          // the cell's scalar gradient: the normal of its isosurfaces, turned
          // towards the eye's side of them (the ray's); lit flat, as seen
          // from the cell's centroid
          double normal[3] = { 0, 0, 0 }, cellToEye[3] = { toEye[0], toEye[1], toEye[2] };
          const int64_t t = hits[h].Tet;
          if (surfaces && surfaces->Lighting.Enabled && !mesh.CellScalars)
          {
            double side = 0, centre[3] = { 0, 0, 0 };
            for (int q = 0; q < 4; ++q)
            {
              const int64_t id = mesh.Tets[4 * t + q];
              for (int c = 0; c < 3; ++c)
              {
                normal[c] += mesh.Scalars[id] * planes[t][4 * q + c];
                centre[c] += 0.25 * mesh.Points[3 * id + c];
              }
            }
            for (int c = 0; c < 3; ++c)
            {
              side += normal[c] * toEye[c];
            }
            double length = 0;
            for (int c = 0; c < 3; ++c)
            {
              normal[c] = side < 0 ? -normal[c] : normal[c];
              if (perspective)
              {
                cellToEye[c] = eye[c] / eye[3] - centre[c];
                length += cellToEye[c] * cellToEye[c];
              }
            }
            length = std::sqrt(length);
            const double normalLength =
              std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
            for (int c = 0; c < 3 && perspective; ++c)
            {
              // the eye at the centroid: seen along the normal
              cellToEye[c] = length > 0 ? cellToEye[c] / length
                                        : (normalLength > 0 ? normal[c] / normalLength : toEye[c]);
            }
          }
          const Hit& hit = hits[h];
          // the part of the segment from t0 to t1 (scalars and values linear along it)
          auto part = [&](double t0, double t1)
          {
            const double span = hit.TOut - hit.TIn;
            const double f0 = span > 0 ? (t0 - hit.TIn) / span : 0.0;
            const double f1 = span > 0 ? (t1 - hit.TIn) / span : 1.0;
            const double D = (t1 - t0) * len;
            const double s0 = hit.SIn + f0 * (hit.SOut - hit.SIn);
            const double s1 = hit.SIn + f1 * (hit.SOut - hit.SIn);
            std::array<double, 4> v0, v1;
            for (int c = 0; c < 4; ++c)
            {
              v0[c] = hit.VIn[c] + f0 * (hit.VOut[c] - hit.VIn[c]);
              v1[c] = hit.VIn[c] + f1 * (hit.VOut[c] - hit.VIn[c]);
            }
            if (layout == Layout::ColourOpacity)
            {
              CompositeSegment2(tf, *opacity, s0, s1, v0[0], v1[0], D, acc);
            }
            else if (layout == Layout::RGBTau)
            {
              CompositeLinear(v0, v1, D, acc);
            }
            else
            {
              CompositeSegment(tf, s0, s1, D, acc, surfaces, normal, cellToEye);
            }
          };
          // the layers in front of the segment, then the segment cut at those inside it
          for (; nextLayer < layers.size() && layers[nextLayer].first <= hit.TIn; ++nextLayer)
          {
            compositeLayer(layers[nextLayer].second);
          }
          if (nextLayer == layers.size() || layers[nextLayer].first >= hit.TOut)
          {
            part(hit.TIn, hit.TOut); // the whole segment: bit for bit as without layers
            continue;
          }
          double from = hit.TIn;
          for (; nextLayer < layers.size() && layers[nextLayer].first < hit.TOut; ++nextLayer)
          {
            part(from, layers[nextLayer].first);
            compositeLayer(layers[nextLayer].second);
            from = layers[nextLayer].first;
          }
          part(from, hit.TOut);
        }
        for (; nextLayer < layers.size(); ++nextLayer)
        {
          compositeLayer(layers[nextLayer].second); // behind the volume
        }
        for (int c = 0; c < 4; ++c)
        {
          rgba[4 * pixel + c] = static_cast<float>(acc[c]);
        }
      }
    }
  };
  int n =
    threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (int w = 1; w < n; ++w)
  {
    pool.emplace_back(worker);
  }
  worker();
  for (std::thread& th : pool)
  {
    th.join();
  }
}
}
