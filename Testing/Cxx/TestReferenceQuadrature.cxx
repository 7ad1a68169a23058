// Validates the exact reference against brute-force quadrature: for a few
// rays through a small mesh, the emission-absorption integral evaluated by
// composite Simpson quadrature on a fine grid (scalar from barycentric
// interpolation at each sample, transfer function evaluated at the sample)
// must match ppi::RenderExact's pixel. The same with two lit isosurfaces
// (a layer composited where the sampled scalar crosses each value, lit with
// its cell's gradient) in the volume, and alone (surfaces only). And the
// dependent layouts: colour from one scalar, attenuation from another through
// its own function; r, g, b, tau interpolated per point.
#include "ppiReference.h"
#include "ppiTetra.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace
{
// the tetrahedron containing x (barycentric), or -1
int Locate(const std::vector<double>& pts, const std::vector<int64_t>& tets, const double x[3],
  double bary[4])
{
  for (size_t t = 0; t < tets.size() / 4; ++t)
  {
    const double* p[4];
    for (int k = 0; k < 4; ++k)
    {
      p[k] = &pts[3 * tets[4 * t + k]];
    }
    double m[3][3], r[3];
    for (int i = 0; i < 3; ++i)
    {
      for (int k = 0; k < 3; ++k)
      {
        m[i][k] = p[k + 1][i] - p[0][i];
      }
      r[i] = x[i] - p[0][i];
    }
    const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
      m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
      m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    double l[3];
    for (int k = 0; k < 3; ++k)
    {
      double mk[3][3];
      for (int i = 0; i < 3; ++i)
      {
        for (int j = 0; j < 3; ++j)
        {
          mk[i][j] = j == k ? r[i] : m[i][j];
        }
      }
      l[k] = (mk[0][0] * (mk[1][1] * mk[2][2] - mk[1][2] * mk[2][1]) -
               mk[0][1] * (mk[1][0] * mk[2][2] - mk[1][2] * mk[2][0]) +
               mk[0][2] * (mk[1][0] * mk[2][1] - mk[1][1] * mk[2][0])) /
        det;
    }
    bary[1] = l[0];
    bary[2] = l[1];
    bary[3] = l[2];
    bary[0] = 1 - l[0] - l[1] - l[2];
    if (*std::min_element(bary, bary + 4) >= -1e-12)
    {
      return static_cast<int>(t);
    }
  }
  return -1;
}
}

int main()
{
  // a cube split into 5 tetrahedra, point scalars, transfer function with an
  // opacity peak and colour nodes inside the cells
  const std::vector<double> pts = { 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1,
    0, 1, 1 };
  const std::vector<int64_t> tets = { 0, 1, 3, 4, 1, 2, 3, 6, 1, 4, 5, 6, 3, 4, 6, 7, 1, 3, 4, 6 };
  const std::vector<double> scalars = { 0.0, 0.3, 0.9, 0.5, 0.7, 1.0, 0.2, 0.6 };
  ppi::TransferFunction tf;
  tf.Nodes = { 0.0, 0.4, 0.45, 0.5, 1.0 };
  tf.Values = { { 1, 0, 0, 0.5 }, { 0, 1, 0, 1.0 }, { 0, 0, 1, 30.0 }, { 1, 1, 0, 0.5 },
    { 0, 1, 1, 3.0 } };
  ppi::Mesh mesh;
  mesh.Points = pts.data();
  mesh.Tets = tets.data();
  mesh.NumberOfTets = 5;
  mesh.Scalars = scalars.data();
  // orthographic view down -z onto the unit square: clip = (2x-1, 2y-1, -(2z-... ))
  ppi::View view;
  const double m[16] = { 2, 0, 0, -1, 0, 2, 0, -1, 0, 0, -1, 0.5, 0, 0, 0, 1 }; // z in [-0.5, 1.5]
  std::copy(m, m + 16, view.WorldToClip);
  view.Width = view.Height = 7;

  // two isosurfaces, lit by two lights (the rays look down -z: towards the eye is +z)
  ppi::Isosurfaces iso;
  iso.Values = { 0.3517, 0.6183 }; // no ray meets one exactly on a face (rational grid)
  iso.Colours = { { 0.9, 0.8, 0.1, 0.5 }, { 0.2, 0.6, 1.0, 0.35 } };
  iso.Lighting.Enabled = true;
  ppi::Light key, fill;
  key.Direction = { 0.0, 0.0, -1.0 };
  const double f = 1.0 / std::sqrt(3.0);
  fill.Direction = { f, -f, -f };
  fill.Colour = { 0.5, 0.45, 0.4 };
  iso.Lighting.Lights = { key, fill };
  const double toEye[3] = { 0, 0, 1 };

  // dependent components: a second scalar through its own opacity function
  // (colour from tf at the scalar), or r, g, b, tau per point
  const std::vector<double> second = { 0.8, 0.1, 0.4, 0.95, 0.0, 0.55, 0.7, 0.25 };
  ppi::TransferFunction opacity;
  opacity.Nodes = { 0.0, 0.3, 0.35, 0.7, 1.0 };
  opacity.Values = { { 1, 1, 1, 0.2 }, { 1, 1, 1, 4.0 }, { 1, 1, 1, 12.0 }, { 1, 1, 1, 0.1 },
    { 1, 1, 1, 2.0 } };
  std::vector<double> rgbTau;
  for (size_t i = 0; i < scalars.size(); ++i)
  {
    rgbTau.insert(rgbTau.end(), { scalars[i], second[i], 1 - scalars[i], 6.0 * second[i] });
  }

  int failures = 0;
  for (int variant = 0; variant < 5; ++variant)
  {
    const char* names[5] = { "volume", "volume and two lit isosurfaces", "isosurfaces only",
      "two scalars (colour, opacity)", "r, g, b, tau per point" };
    const ppi::Isosurfaces* surfaces = variant == 0 || variant > 2 ? nullptr : &iso;
    iso.SurfacesOnly = variant == 2;
    mesh.Components = variant == 3 ? ppi::Layout::ColourOpacity
                                   : (variant == 4 ? ppi::Layout::RGBTau : ppi::Layout::Scalar);
    mesh.Values = variant == 3 ? second.data() : (variant == 4 ? rgbTau.data() : nullptr);
    std::vector<float> image;
    ppi::RenderExact(mesh, tf, view, image, 1, surfaces, &opacity);
    double worst = 0;
    for (int j = 0; j < view.Height; ++j)
    {
      for (int i = 0; i < view.Width; ++i)
      {
        const double x = (i + 0.5) / view.Width, y = (j + 0.5) / view.Height;
        // ray from z = 1.5 (near) to z = -0.5 (far); integrate z from 1 down to 0
        const int n = 200000;
        const double h = 1.0 / n;
        double opticalDepth = 0, color[3] = { 0, 0, 0 };
        double layers = 1; // transmittance of the surface layers crossed so far
        // tf (and the scalar, and its cell's gradient) at height z
        auto sample = [&](double z, double out[4], double* scalar, double gradient[3])
        {
          const double p[3] = { x, y, z };
          double b[4];
          const int t = Locate(pts, tets, p, b);
          double s = 0, o = 0, direct[4] = { 0, 0, 0, 0 };
          for (int k = 0; k < 4 && t >= 0; ++k)
          {
            s += b[k] * scalars[tets[4 * t + k]];
            o += b[k] * second[tets[4 * t + k]];
            for (int c = 0; c < 4; ++c)
            {
              direct[c] += b[k] * rgbTau[4 * tets[4 * t + k] + c];
            }
          }
          std::array<double, 4> v = tf.Evaluate(s);
          if (variant == 3)
          {
            v[3] = opacity.Evaluate(o)[3];
          }
          if (variant == 4)
          {
            std::copy(direct, direct + 4, v.begin());
          }
          for (int c = 0; c < 4; ++c)
          {
            out[c] = t >= 0 && !iso.SurfacesOnly ? v[c] : 0;
          }
          *scalar = t >= 0 ? s : std::nan("");
          gradient[0] = gradient[1] = gradient[2] = 0;
          if (t >= 0)
          {
            double q[4][3], g[16];
            for (int k = 0; k < 4; ++k)
            {
              for (int c = 0; c < 3; ++c)
              {
                q[k][c] = pts[3 * tets[4 * t + k] + c];
              }
            }
            ppi::TetHalfSpaces(q, g);
            for (int k = 0; k < 4; ++k)
            {
              for (int c = 0; c < 3; ++c)
              {
                gradient[c] += scalars[tets[4 * t + k]] * g[4 * k + c];
              }
            }
          }
        };
        // midpoint rule for the optical depth, trapezoid for emission, on a fine grid
        double prev[4], prevS, prevG[3];
        sample(1.0, prev, &prevS, prevG);
        for (int k = 1; k <= n; ++k)
        {
          double cur[4], curS, curG[3];
          sample(1.0 - k * h, cur, &curS, curG);
          const double tau = 0.5 * (prev[3] + cur[3]);
          const double T0 = std::exp(-opticalDepth) * layers;
          opticalDepth += tau * h;
          const double T1 = std::exp(-opticalDepth) * layers;
          for (int c = 0; c < 3; ++c)
          {
            color[c] += 0.5 * (prev[c] * prev[3] * T0 + cur[c] * cur[3] * T1) * h;
          }
          for (size_t v = 0; surfaces && v < iso.Values.size(); ++v)
          {
            const double a = prevS - iso.Values[v], b = curS - iso.Values[v];
            if ((a >= 0) != (b >= 0)) // crossed between the samples: the layer at the crossing
            {
              const double Tc = 0.5 * (T0 + T1);
              // the normal towards the eye's side; parallel rays: seen along toEye
              const double side = prevG[0] * toEye[0] + prevG[1] * toEye[1] + prevG[2] * toEye[2];
              const double normal[3] = { side < 0 ? -prevG[0] : prevG[0],
                side < 0 ? -prevG[1] : prevG[1], side < 0 ? -prevG[2] : prevG[2] };
              const std::array<double, 3> rgb = ppi::ShadeSurface(iso.Lighting,
                { iso.Colours[v][0], iso.Colours[v][1], iso.Colours[v][2] }, normal, toEye);
              for (int c = 0; c < 3; ++c)
              {
                color[c] += Tc * iso.Colours[v][3] * rgb[c];
              }
              layers *= 1 - iso.Colours[v][3];
            }
          }
          std::copy(cur, cur + 4, prev);
          prevS = curS;
          std::copy(curG, curG + 3, prevG);
        }
        const double want[4] = { color[0], color[1], color[2],
          1 - std::exp(-opticalDepth) * layers };
        for (int c = 0; c < 4; ++c)
        {
          const double got = image[4 * (j * view.Width + i) + c];
          const double err = std::abs(got - want[c]);
          worst = std::max(worst, err);
          if (err > 2e-5)
          {
            std::printf("FAIL %s, pixel (%d,%d) channel %d: reference %.9f quadrature %.9f\n",
              names[variant], i, j, c, got, want[c]);
            ++failures;
          }
        }
      }
    }
    std::printf("%s: 49 rays through 5 tetrahedra: worst |reference - quadrature| = %.3g (bound "
                "2e-5)\n",
      names[variant], worst);
  }
  std::printf("%d failures\n", failures);
  return failures == 0 ? 0 : 1;
}
