//VTK::System::Dec
//PPI::Defines
//VTK::Output::Dec
// Integrates the ray segment through one tetrahedron: exact entry and exit
// (Cyrus-Beck on the barycentric half-spaces and the near plane), scalars at
// both ends, colour and attenuation from the transfer function, then
//   PPI_MODE PPI_MODE_AVERAGE: the average colour/attenuation approximation (VTK's),
//   PPI_MODE PPI_MODE_TABLE: partial pre-integration, Psi from the table,
//   PPI_MODE PPI_MODE_EXACT: partial pre-integration, Psi in closed form (float).
// (the mapper defines these and every other constant shared with C++)
// Features chosen per render by the mapper (only what the scene needs):
//   PPI_PERSPECTIVE    rays from the eye, else parallel rays
//   PPI_SPLIT          cells that nodes cut come as one piece per interval
//                      between nodes: clip the segment to the piece's
//   PPI_NODES          nodes cut some cells, not split: find the function's
//                      value at both ends among the nodes, and (but in
//                      AVERAGE mode) integrate the parts between the nodes
//                      the segment crosses, front to back
//   PPI_CONSTANT_TAU   attenuation is the same everywhere: Psi(a,a) closed form
//   PPI_CELL_SCALARS   one scalar per cell: constant colour and attenuation
//   PPI_OPAQUE_DEPTH   stop segments at the opaque geometry's depth
//   PPI_PEEL           inside VTK's dual depth peeling (PPI_PEEL_INIT, _PEELING
//                      or _BLENDING: the pass's stage): the segment's parts
//                      in the two depth ranges the pass gives this pixel,
//                      behind (gl_FragData[0]) and in front of (gl_FragData[1])
//                      the translucent layers of this peel
//   PPI_ISOSURFACES    (with PPI_SPLIT) iso values are nodes too: a piece whose
//                      lower bound is one composites that surface's layer
//                      (its colour lit or not by the geometry shader,
//                      PPI_SHADE) where its segment meets it
//   PPI_SURFACES_ONLY  ... and nothing else (ISOSURFACE_BLEND)
//   PPI_LISTS          cells overlap (ppiGLFragmentLists): listPass 0 marks
//                      the pixels the overlapping cells cover (then copied to
//                      the texture listMask: a storage-buffer read in every
//                      fragment cost llvmpipe 40-80 % of the draw); in pass 1
//                      a fragment on a marked pixel goes to the pixel's list
//                      with its sort keys (the depths of its cell's segment's
//                      midpoint and of its own), not to the image
//   PPI_TWO_SCALARS    dependent components, 2: colour from the scalar through
//                      the nodes, attenuation from a second scalar through the
//                      opacity nodes; the parts between the crossings of both,
//                      merged in ray order, integrated front to back
//   PPI_DIRECT_RGBA    dependent components, 4: r, g, b, tau per point, linear;
//                      with PPI_CELL_SCALARS (2 or 4 components of cell data)
//                      r, g, b, tau per cell, constant
// Output is premultiplied RGBA for back-to-front "over" blending.
// Along this fragment's ray x(sigma) = x + sigma d each quantity is
// q(x) + sigma q', q(x) interpolated over the face, q' from the cell (see the
// geometry shader).
in vec3 positionVC;
in vec4 faceBary;
flat in vec4 cellBary;
in vec2 faceScalarNear;
flat in vec2 cellScalarNear;
flat in vec4 interval;       // x_{j-1}, 1 / (x_j - x_{j-1}), clip bounds
flat in vec4 intervalValue0; // the function at x_{j-1}
flat in vec4 intervalValue1; // the function at x_j
flat in int intervalIndex;   // j
#ifdef PPI_ISOSURFACES
flat in vec4 surface;        // the surface at x_{j-1}: rgb, opacity (0: none)
#endif
#if defined(PPI_TWO_SCALARS) || defined(PPI_DIRECT_RGBA)
in vec4 faceValue;           // the second point values at x (see the geometry shader)
flat in vec4 cellValue;
#endif
#ifdef PPI_LISTS
//PPI::ListNodes
uniform int listPass;
uniform sampler2D listMask; // 1 where the pixel keeps a list (pass 1)
uniform int listWidth;
uniform int listCapacity;
#endif
#ifdef PPI_TWO_SCALARS
uniform samplerBuffer opacityPositions;     // sorted values of the opacity function's nodes
uniform samplerBuffer opacityValues;        // tau (in .a) at each
uniform int opacityCount;
#endif
uniform vec3 eyeVC;        // perspective: the eye; parallel: the direction of view
#if PPI_MODE == PPI_MODE_TABLE
uniform sampler2D psiTexture;
uniform vec2 psiMap;                        // texture coordinate = u * x + y
#endif
#if PPI_MODE == PPI_MODE_EXACT
#define PPI_PSI_SERIES_SIZE ((PPI_PSI_SERIES_ORDER + 1) * (PPI_PSI_SERIES_ORDER + 2) / 2)
// Psi = sum_n sum_k c[n(n+1)/2 + k] a^(n-k) b^k, n <= PPI_PSI_SERIES_ORDER
uniform float psiSeries[PPI_PSI_SERIES_SIZE];
#endif
uniform samplerBuffer nodePositions;        // sorted scalar values of the nodes
uniform samplerBuffer nodeValues;           // rgb, tau at each node
uniform int nodeCount;
#if defined(PPI_OPAQUE_DEPTH) || defined(PPI_PEEL)
uniform vec2 viewportScale;                 // 2 / this image's size
uniform vec2 depthScale;                    // the depth textures' size / this image's
uniform mat4 DCVCMatrix;                    // clip to view (inverse projection)
#endif
#ifdef PPI_OPAQUE_DEPTH
uniform sampler2D opaqueDepthTexture;       // window depth of opaque geometry, this viewport
#endif
#ifdef PPI_PEEL
// vtkDualDepthPeelingPass's textures (its names; it binds them): depths
// (-near, far) of the layers peeled so far and of this peel, the opaque depth
uniform sampler2D outerDepthTex;
uniform sampler2D innerDepthTex;
uniform sampler2D opaqueDepthTex;
uniform sampler2D depthRangeTex;
#endif
// along this fragment's ray: its direction and the rates of the barycentrics
// and of the scalar and near-plane distance (set by main)
vec3 d;
vec2 dScalarNear;
#ifdef PPI_ISOSURFACES
float tSurface = 0.0; // sigma where s = x_{j-1}: where the ray meets this piece's surface
#endif

float nodePosition(int i)
{
  return texelFetch(nodePositions, i).r;
}

// The index of the first of count sorted positions above s, searched from
// index `from` on (the first node > s, or count).
int firstAbove(samplerBuffer positions, int count, int from, float s)
{
  int i = from;
  while (i < count && texelFetch(positions, i).r <= s)
  {
    ++i;
  }
  return i;
}

// The transfer function at s, given upper = the index of the first node > s.
// Written without branches: a CPU renderer (llvmpipe) pays for every branch
// of a shader whether it is taken or not.
vec4 transferFunctionAt(float s, int upper)
{
  int i1 = clamp(upper, 0, nodeCount - 1);
  int i0 = max(i1 - 1, 0);
  float x0 = nodePosition(i0);
  float x1 = nodePosition(i1);
  float f = x1 > x0 ? clamp((s - x0) / (x1 - x0), 0.0, 1.0) : float(s >= x1);
  return mix(texelFetch(nodeValues, i0), texelFetch(nodeValues, i1), f);
}

#ifdef PPI_TWO_SCALARS
// The attenuation of the opacity function at o, given upper = the index of
// the first opacity node > o (as transferFunctionAt).
float opacityAt(float o, int upper)
{
  int i1 = clamp(upper, 0, opacityCount - 1);
  int i0 = max(i1 - 1, 0);
  float x0 = texelFetch(opacityPositions, i0).r;
  float x1 = texelFetch(opacityPositions, i1).r;
  float f = x1 > x0 ? clamp((o - x0) / (x1 - x0), 0.0, 1.0) : float(o >= x1);
  return mix(texelFetch(opacityValues, i0).a, texelFetch(opacityValues, i1).a, f);
}
#endif

#if PPI_MODE == PPI_MODE_EXACT
// exp(x^2) erfc(x), x >= 0, relative error < 1.2e-7 (Numerical Recipes' erfcc
// with the exp(-x^2) factor removed analytically).
float erfcx(float x)
{
  float t = 1.0 / (1.0 + 0.5 * x);
  return t * exp(-1.26551223 + t * (1.00002368 + t * (0.37409196 + t * (0.09678418 +
    t * (-0.18628806 + t * (0.27886807 + t * (-1.13520398 + t * (1.48851587 +
    t * (-0.82215223 + t * 0.17087277)))))))));
}

// Dawson's integral, x >= 0 (Rybicki's method, h = 0.4, relative error ~2e-7).
float dawson(float x)
{
  if (x < 0.2)
  {
    float x2 = x * x;
    return x * (1.0 - 0.666666667 * x2 * (1.0 - 0.4 * x2 * (1.0 - 0.285714286 * x2)));
  }
  if (x > 50.0)
  {
    return 0.5 / x * (1.0 + 0.5 / (x * x));
  }
  const float h = 0.4;
  float n0 = 2.0 * floor(0.5 * x / h + 0.5);
  float xp = x - n0 * h;
  float e1 = exp(2.0 * xp * h);
  float e2 = e1 * e1;
  float d1 = n0 + 1.0;
  float d2 = d1 - 2.0;
  float sum = 0.0;
  // c_i = exp(-((2i - 1) h)^2)
  const float c[6] = float[6](0.852143789, 0.236927759, 0.0183156389, 0.000393669041,
    2.35177459e-06, 3.90893843e-09);
  for (int i = 0; i < 6; ++i)
  {
    sum += c[i] * (e1 / d1 + 1.0 / (d2 * e1));
    d1 += 2.0;
    d2 -= 2.0;
    e1 *= e2;
  }
  return 0.5641895835 * exp(-xp * xp) * sum;
}

// Psi(a, b) in closed form, float (see Core/ppiPsi.cxx)
float psiExact(float a, float b, float zeta)
{
  float s = a + b;
  if (s < 0.25)
  {
    float value = 0.0;
    float an[PPI_PSI_SERIES_ORDER + 1];
    an[0] = 1.0;
    for (int n = 1; n <= PPI_PSI_SERIES_ORDER; ++n)
    {
      an[n] = an[n - 1] * a;
    }
    for (int n = PPI_PSI_SERIES_ORDER; n >= 0; --n)
    {
      float term = 0.0;
      float bk = 1.0;
      for (int k = 0; k <= n; ++k)
      {
        term += psiSeries[n * (n + 1) / 2 + k] * an[n - k] * bk;
        bk *= b;
      }
      value += term;
    }
    return value;
  }
  if (isinf(s))
  {
    return 0.0;
  }
  float d = b - a;
  if (abs(d) <= 1.0e-6 * s)
  {
    float m = 0.5 * s;
    return (1.0 - exp(-m)) / m;
  }
  float r = sqrt(2.0 * abs(d));
  if (d > 0.0)
  {
    return 1.77245385 / r * (erfcx(a / r) - zeta * erfcx(b / r)); // sqrt(pi / (2d))
  }
  return 2.0 / r * (dawson(a / r) - zeta * dawson(b / r));
}
#endif

// Premultiplied colour and opacity of a segment of length D along which colour
// and attenuation vary linearly from front to back.
vec4 integrate(vec4 front, vec4 back, float D)
{
  float a = max(front.a, 0.0) * D;
  float b = max(back.a, 0.0) * D;
  float zeta = exp(-0.5 * (a + b));
#if PPI_MODE == PPI_MODE_AVERAGE
  return vec4(0.5 * (front.rgb + back.rgb) * (1.0 - zeta), 1.0 - zeta);
#else
  if (a + b < 0.05)
  {
    // thin segment: 1 - Psi and Psi - zeta to second order (ppi::Psi's series;
    // absolute error below (a+b)^3/24 < 6e-6, relative to alpha below 2.6e-4)
    float omp = (2.0 * a + b) / 6.0 - (8.0 * a * a + 9.0 * a * b + 3.0 * b * b) / 120.0;
    float pmz = (a + 2.0 * b) / 6.0 - (7.0 * a * a + 21.0 * a * b + 12.0 * b * b) / 120.0;
    return vec4(front.rgb * omp + back.rgb * pmz, 1.0 - zeta);
  }
#ifdef PPI_CONSTANT_TAU
  float psi = (1.0 - exp(-a)) / a;
#elif PPI_MODE == PPI_MODE_TABLE
  // the table's index u = 1 - (1 + tau D)^(-1/4) (ppi::PsiIndex::FourthRoot)
  vec2 u = 1.0 - inversesqrt(sqrt(1.0 + vec2(a, b)));
  float psi = textureLod(psiTexture, u * psiMap.x + psiMap.y, 0.0).r;
#else
  float psi = psiExact(a, b, zeta);
#endif
  return vec4(front.rgb * (1.0 - psi) + back.rgb * (psi - zeta), 1.0 - zeta);
#endif
}

#if defined(PPI_OPAQUE_DEPTH) || defined(PPI_PEEL)
// sigma where this pixel's ray reaches window depth z (the ray runs away from the eye: d.z < 0)
float sigmaAtDepth(float z)
{
  vec4 ndc = vec4(gl_FragCoord.xy * viewportScale - 1.0, 2.0 * z - 1.0, 1.0);
  vec4 view = DCVCMatrix * ndc;
  return (view.z / view.w - positionVC.z) / d.z;
}
#endif

vec4 shade(float tIn, float tOut);

void main()
{
#ifdef PPI_LISTS
  uint listPixel = uint(gl_FragCoord.y) * uint(listWidth) + uint(gl_FragCoord.x);
  if (listPass == 0)
  {
    heads[listPixel] = PPI_LIST_MASKED;
    gl_FragData[0] = vec4(0.0);
    return;
  }
  bool listed = texelFetch(listMask, ivec2(gl_FragCoord.xy), 0).r > 0.5;
#endif
#ifdef PPI_PERSPECTIVE
  d = positionVC - eyeVC;
  vec4 dBary = faceBary - cellBary;
  dScalarNear = faceScalarNear - cellScalarNear;
  // the eye exactly in a face plane (beta = 0 there): the ray runs in that
  // plane or leaves it at the eye, behind the near plane: the plane says nothing
  bvec4 usable = notEqual(cellBary, vec4(0.0));
#else
  d = eyeVC;
  vec4 dBary = cellBary;
  dScalarNear = cellScalarNear;
  bvec4 usable = bvec4(true);
#endif
  // the cell is where all beta_k(sigma) >= 0, the view where the near plane's is
  // (a zero rate would make sigma NaN, which must not reach the selections
  // below: GLSL does not promise that mix() with a boolean mask ignores a NaN)
  vec4 t = -faceBary / mix(dBary, vec4(1.0), equal(dBary, vec4(0.0)));
  vec4 entering = mix(vec4(-3.0e38), t, bvec4(vec4(greaterThan(dBary, vec4(0.0))) * vec4(usable)));
  vec4 leaving = mix(vec4(3.0e38), t, bvec4(vec4(lessThan(dBary, vec4(0.0))) * vec4(usable)));
  float tIn = max(max(entering.x, entering.y), max(entering.z, entering.w));
  float tOut = min(min(leaving.x, leaving.y), min(leaving.z, leaving.w));
  // a ray parallel to a face plane is inside only where beta >= 0 (a ray
  // exactly in a face shared by two cells reaches only the one cell
  // rasterisation gives the pixel to)
  if (any(bvec4(vec4(lessThan(faceBary, vec4(0.0))) * vec4(equal(dBary, vec4(0.0))))))
  {
    discard;
  }
  // the near plane (one division: the shader pays for both sides of a branch)
  float tNear = -faceScalarNear.y / (dScalarNear.y != 0.0 ? dScalarNear.y : 1.0);
  tIn = dScalarNear.y > 0.0 ? max(tIn, tNear) : tIn;
  tOut = dScalarNear.y < 0.0 ? min(tOut, tNear) : tOut;
#ifdef PPI_LISTS
  float cellIn = tIn, cellOut = tOut; // the cell's segment, before a piece clips it
#endif
#ifdef PPI_SPLIT
  {
    // a piece of a cell that nodes cut: the part of the segment where the
    // scalar s = s0 + sigma ds lies in this interval (neighbouring pieces
    // compute their common bound identically: they share the cell and the triangle)
    float s0 = faceScalarNear.x;
    float ds = dScalarNear.x;
    float r = 1.0 / (ds != 0.0 ? ds : 1.0);
    float ta = (interval.z - s0) * r;
    float tb = (interval.w - s0) * r;
#ifdef PPI_ISOSURFACES
    tSurface = ta;
#endif
    tIn = ds != 0.0 ? max(tIn, min(ta, tb)) : tIn;
    tOut = ds != 0.0 ? min(tOut, max(ta, tb)) : tOut;
    if (ds == 0.0 && (s0 < interval.z || s0 > interval.w))
    {
      discard;
    }
  }
#endif
#ifdef PPI_OPAQUE_DEPTH
  {
    // the opaque surface seen through this pixel: the ray stops at its depth
    float depth = texelFetch(opaqueDepthTexture, ivec2(gl_FragCoord.xy * depthScale), 0).r;
    if (depth < 1.0 && d.z < 0.0)
    {
      tOut = min(tOut, sigmaAtDepth(depth));
#ifdef PPI_LISTS
      cellOut = min(cellOut, sigmaAtDepth(depth));
#endif
    }
  }
#endif
#ifdef PPI_PEEL
  {
    // the pass's depth ranges for this pixel (as it computes them for VTK's
    // ray caster, vtkDualDepthPeelingPass::PreReplaceVolumetricShaderValues):
    // front (x, y) and back (z, w), empty where x >= y
    ivec2 pixel = ivec2(gl_FragCoord.xy * depthScale);
    vec4 range = vec4(1.0, 0.0, 1.0, 0.0);
#if defined(PPI_PEEL_INIT)
    vec2 inner = texelFetch(innerDepthTex, pixel, 0).xy;
    vec2 outer = texelFetch(outerDepthTex, pixel, 0).xy;
    bool opaque = outer.y >= 0.0;
    if (inner.x == -1.0)
    {
      range.zw = vec2(0.0, opaque ? inner.y : 1.0); // no translucent layer here
    }
    else
    {
      range = vec4(0.0, -inner.x, inner.y, opaque ? outer.y : 1.0);
    }
#elif defined(PPI_PEEL_PEELING)
    vec2 inner = texelFetch(innerDepthTex, pixel, 0).xy;
    vec2 outer = texelFetch(outerDepthTex, pixel, 0).xy;
    float opaqueDepth = texelFetch(opaqueDepthTex, pixel, 0).x;
    if (outer.x == -1.0)
    {
      discard; // peeled already
    }
    bool onlyBack = -outer.x == inner.y && -inner.x == outer.y;
    bool noInner = inner.x == -1.0;
    float frontEnd = noInner ? outer.y : -inner.x;
    bool behindOpaque = frontEnd >= opaqueDepth;
    range.xy = onlyBack ? vec2(1.0, 0.0) : vec2(-outer.x, min(frontEnd, opaqueDepth));
    range.zw = behindOpaque || noInner ? vec2(1.0, 0.0) : vec2(inner.y, outer.y);
#else
    vec2 depthRange = texelFetch(depthRangeTex, pixel, 0).xy;
    if (depthRange.x == -1.0)
    {
      discard; // peeled already
    }
    range.zw = vec2(-depthRange.x, depthRange.y);
#endif
    // as ray parameters: a range ending at the far plane leaves the segment's end
    float f0 = range.x < range.y ? max(tIn, sigmaAtDepth(range.x)) : 0.0;
    float f1 = range.x < range.y ? (range.y < 1.0 ? min(tOut, sigmaAtDepth(range.y)) : tOut) : 0.0;
    float b0 = range.z < range.w ? max(tIn, sigmaAtDepth(range.z)) : 0.0;
    float b1 = range.z < range.w ? (range.w < 1.0 ? min(tOut, sigmaAtDepth(range.w)) : tOut) : 0.0;
    if (!(f1 > f0) && !(b1 > b0))
    {
      discard;
    }
    gl_FragData[0] = b1 > b0 ? shade(b0, b1) : vec4(0.0);
#ifndef PPI_PEEL_BLENDING
    gl_FragData[1] = f1 > f0 ? shade(f0, f1) : vec4(0.0);
#endif
    return;
  }
#endif
  if (!(tOut > tIn))
  {
    discard;
  }
  vec4 colour = shade(tIn, tOut);
#ifdef PPI_LISTS
  if (listed)
  {
    uint i = atomicAdd(listCount, 1u);
    if (i < uint(listCapacity))
    {
      // keys: view depths (monotonic along the ray) of the midpoints
      float key = -(positionVC.z + 0.5 * (cellIn + cellOut) * d.z);
      float pieceKey = -(positionVC.z + 0.5 * (tIn + tOut) * d.z);
      uint next = atomicExchange(heads[listPixel], i);
      listStore(i, 0u, uvec4(next, floatBitsToUint(key), floatBitsToUint(pieceKey), 0u));
      listStore(i, 1u, floatBitsToUint(colour));
    }
    colour = vec4(0.0);
  }
#endif
  gl_FragData[0] = colour;
}

// The segment from sigma = tIn to tOut, integrated: premultiplied RGBA.
vec4 shade(float tIn, float tOut)
{
#ifdef PPI_ISOSURFACES
  // the ray meets the surface where this piece's lower bound clipped one end
  // of the segment: inside the cell, behind the near plane, in front of the
  // opaque depth (the neighbouring piece computes the same sigma: it is not
  // drawn twice)
  bool onSurface = surface.a > 0.0 && dScalarNear.x != 0.0 && tSurface >= tIn && tSurface <= tOut;
#ifdef PPI_SURFACES_ONLY
  if (!onSurface)
  {
    return vec4(0.0);
  }
#endif
#endif
  float D = (tOut - tIn) * length(d);
  float sF = faceScalarNear.x + tIn * dScalarNear.x;
  float sB = faceScalarNear.x + tOut * dScalarNear.x;
#if defined(PPI_NODES) || defined(PPI_TWO_SCALARS)
  // not split, and nodes cut some cells: the first nodes > sF and > sB, from
  // the cell's first interval (no iteration where no node cuts the cell)
  int upperF = firstAbove(nodePositions, nodeCount, intervalIndex, sF);
  int upperB = firstAbove(nodePositions, nodeCount, intervalIndex, sB);
  vec4 front = transferFunctionAt(sF, upperF);
  vec4 back = transferFunctionAt(sB, upperB);
#else
  // colour and attenuation are linear in s over this piece's interval
  vec4 front = mix(intervalValue0, intervalValue1, clamp((sF - interval.x) * interval.y, 0.0, 1.0));
  vec4 back = mix(intervalValue0, intervalValue1, clamp((sB - interval.x) * interval.y, 0.0, 1.0));
#endif
#if defined(PPI_TWO_SCALARS) || defined(PPI_DIRECT_RGBA)
#ifdef PPI_PERSPECTIVE
  vec4 dValue = faceValue - cellValue;
#else
  vec4 dValue = cellValue;
#endif
#endif
#if defined(PPI_DIRECT_RGBA) && defined(PPI_CELL_SCALARS)
  // dependent components of cell data: the cell's constant colour and attenuation
  float zeta = exp(-max(cellValue.a, 0.0) * D);
  return vec4(cellValue.rgb * (1.0 - zeta), 1.0 - zeta);
#elif defined(PPI_DIRECT_RGBA)
  // colour and attenuation linear along the segment: one step
  return integrate(faceValue + tIn * dValue, faceValue + tOut * dValue, D);
#elif defined(PPI_TWO_SCALARS)
  {
    // colour of c (the scalar) through the colour nodes, attenuation of o
    // through the opacity nodes; both linear along the ray, so the segment's
    // parts between the nodes either crosses have colour and attenuation
    // linear: walk both families' crossings in ray order (each a sorted run
    // of nodes), integrating and compositing the parts front to back
    float oF = faceValue.x + tIn * dValue.x;
    float oB = faceValue.x + tOut * dValue.x;
    int oUpperF = firstAbove(opacityPositions, opacityCount, 0, oF);
    int oUpperB = firstAbove(opacityPositions, opacityCount, 0, oB);
    vec3 cBack = back.rgb;
    float tBack = opacityAt(oB, oUpperB);
    // the colour family: next node cNode, cLeft nodes to cross; the current
    // line from (fc0, c0) to the next crossing (fc1, c1)
    bool cUp = sB > sF;
    int cNode = cUp ? upperF : upperF - 1;
    int cLeft = cUp ? upperB - upperF : upperF - upperB;
    float cPer = sB != sF ? 1.0 / (sB - sF) : 0.0;
    bool oUp = oB > oF;
    int oNode = oUp ? oUpperF : oUpperF - 1;
    int oLeft = oUp ? oUpperB - oUpperF : oUpperF - oUpperB;
    float oPer = oB != oF ? 1.0 / (oB - oF) : 0.0;
    float fc0 = 0.0;
    vec3 c0 = front.rgb;
    float ft0 = 0.0;
    float t0 = opacityAt(oF, oUpperF);
    vec4 value = vec4(c0, t0);
    vec4 result = vec4(0.0);
    float done = 0.0; // the fraction of the segment integrated
    for (int n = cLeft + oLeft; n > 0; --n)
    {
      float fc1 = cLeft > 0 ? clamp((nodePosition(cNode) - sF) * cPer, fc0, 1.0) : 1.0;
      vec3 c1 = cLeft > 0 ? texelFetch(nodeValues, cNode).rgb : cBack;
      float ft1 = oLeft > 0 ? clamp((texelFetch(opacityPositions, oNode).r - oF) * oPer, ft0, 1.0) : 1.0;
      float t1 = oLeft > 0 ? texelFetch(opacityValues, oNode).a : tBack;
      bool colourNext = cLeft > 0 && (oLeft == 0 || fc1 <= ft1);
      float f = max(colourNext ? fc1 : ft1, done);
      // at f the family crossed has its node's value, the other its line's
      vec4 next = vec4(colourNext || !(fc1 > fc0) ? c1 : mix(c0, c1, (f - fc0) / (fc1 - fc0)),
        !colourNext || !(ft1 > ft0) ? t1 : mix(t0, t1, (f - ft0) / (ft1 - ft0)));
      result += (1.0 - result.a) * integrate(value, next, (f - done) * D);
      value = next;
      done = f;
      fc0 = colourNext ? f : fc0;
      c0 = colourNext ? c1 : c0;
      cNode += colourNext ? (cUp ? 1 : -1) : 0;
      cLeft -= colourNext ? 1 : 0;
      ft0 = colourNext ? ft0 : f;
      t0 = colourNext ? t0 : t1;
      oNode += colourNext ? 0 : (oUp ? 1 : -1);
      oLeft -= colourNext ? 0 : 1;
    }
    return result + (1.0 - result.a) * integrate(value, vec4(cBack, tBack), (1.0 - done) * D);
  }
#elif defined(PPI_CELL_SCALARS)
  float zeta = exp(-front.a * D);
  return vec4(front.rgb * (1.0 - zeta), 1.0 - zeta);
#elif defined(PPI_ISOSURFACES)
  {
#ifdef PPI_SURFACES_ONLY
    vec4 volume = vec4(0.0);
#else
    vec4 volume = integrate(front, back, D);
#endif
    vec4 layer = (onSurface ? surface.a : 0.0) * vec4(surface.rgb, 1.0);
    // s grows away from the eye (ds > 0): the piece lies behind its lower
    // bound, the surface at its front; otherwise at its back
    return dScalarNear.x > 0.0 ? layer + (1.0 - layer.a) * volume
                               : volume + (1.0 - volume.a) * layer;
  }
#elif defined(PPI_NODES) && PPI_MODE != PPI_MODE_AVERAGE
  {
    // not split: the nodes between sF and sB cut the segment here, in ray
    // order; colour and attenuation are linear on each part, which is
    // integrated and composited front to back (one fragment per pixel and
    // cell, however many nodes cross it)
    bool up = sB > sF;
    int first = up ? upperF : upperF - 1;
    int count = up ? upperB - upperF : upperF - upperB;
    int step = up ? 1 : -1;
    float perScalar = sB != sF ? 1.0 / (sB - sF) : 0.0;
    vec4 result = vec4(0.0);
    vec4 value = front;
    float done = 0.0; // the fraction of the segment integrated
    for (int n = 0; n < count; ++n)
    {
      int m = first + n * step;
      float f = clamp((nodePosition(m) - sF) * perScalar, done, 1.0);
      vec4 next = texelFetch(nodeValues, m);
      result += (1.0 - result.a) * integrate(value, next, (f - done) * D);
      value = next;
      done = f;
    }
    return result + (1.0 - result.a) * integrate(value, back, (1.0 - done) * D);
  }
#else
  return integrate(front, back, D);
#endif
}
