//VTK::System::Dec
//PPI::Defines
//VTK::Output::Dec
// Integrates the ray segment through one tetrahedron: exact entry and exit
// (Cyrus-Beck on the barycentric half-spaces and the near plane), scalars at
// both ends, colour and attenuation from the transfer function, then
//   PPI_MODE 0: the average colour/attenuation approximation (VTK's),
//   PPI_MODE 1: partial pre-integration, Psi from the table,
//   PPI_MODE 2: partial pre-integration, Psi in closed form (float).
// Features chosen per render by the mapper (only what the scene needs):
//   PPI_PERSPECTIVE    rays from the eye, else parallel rays
//   PPI_SPLIT          split segments of cells that nodes cut at every node
//   PPI_CONSTANT_TAU   attenuation is the same everywhere: Psi(a,a) closed form
//   PPI_CELL_SCALARS   one scalar per cell: constant colour and attenuation
//   PPI_OPAQUE_DEPTH   stop segments at the opaque geometry's depth
// Output is premultiplied RGBA for back-to-front "over" blending.
// Along this fragment's ray x(t) = o + t d each quantity is A + t B, one part
// constant over the cell, the other interpolated over the face (see the
// geometry shader).
in vec3 positionVC;
flat in mat4 barycentric;
flat in vec4 cellBary;
flat in vec4 cellValue;
in vec4 faceValue;
flat in vec2 cellScalarNear;
in vec2 faceScalarNear;
flat in ivec2 nodeRange;   // the nodes strictly inside this cell's scalar range

uniform vec3 eyeVC;        // perspective: the eye; parallel: the direction of view
#if PPI_MODE == 1
uniform sampler2D psiTexture;
uniform vec2 psiMap;                        // texture coordinate = u * x + y
#endif
#if PPI_MODE == 2
uniform float psiSeries[21];                // Psi = sum_n sum_k c[n(n+1)/2 + k] a^(n-k) b^k, n <= 5
#endif
uniform samplerBuffer nodePositions;        // sorted scalar values of the nodes
uniform samplerBuffer nodeValues;           // rgb, tau at each node
uniform int nodeCount;
#ifdef PPI_SPLIT
uniform int maxPieces;
#endif
#ifdef PPI_OPAQUE_DEPTH
uniform sampler2D opaqueDepthTexture;       // window depth of opaque geometry, this viewport
uniform vec2 viewportScale;                 // 2 / viewport size
uniform mat4 DCVCMatrix;                    // clip to view (inverse projection)
#endif

float nodePosition(int i)
{
  return texelFetch(nodePositions, i).r;
}

// index of the first node with position > s among [lo, hi), else hi
int upperBound(float s, int lo, int hi)
{
  while (lo < hi)
  {
    int mid = (lo + hi) / 2;
    if (nodePosition(mid) > s)
    {
      hi = mid;
    }
    else
    {
      lo = mid + 1;
    }
  }
  return lo;
}

// the transfer function at s, given upper = index of the first node > s
vec4 transferFunctionAt(float s, int upper)
{
  if (upper == 0)
  {
    return texelFetch(nodeValues, 0);
  }
  if (upper >= nodeCount)
  {
    return texelFetch(nodeValues, nodeCount - 1);
  }
  float x0 = nodePosition(upper - 1);
  float x1 = nodePosition(upper);
  return mix(texelFetch(nodeValues, upper - 1), texelFetch(nodeValues, upper), (s - x0) / (x1 - x0));
}

#if PPI_MODE == 2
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

// Psi(a, b) in closed form, float (see Representations/Core/ppiPsi.cxx)
float psiExact(float a, float b, float zeta)
{
  float s = a + b;
  if (s < 0.25)
  {
    float value = 0.0;
    float an[6];
    an[0] = 1.0;
    for (int n = 1; n < 6; ++n)
    {
      an[n] = an[n - 1] * a;
    }
    for (int n = 5; n >= 0; --n)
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
#if PPI_MODE == 0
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
#elif PPI_MODE == 1
  vec2 u = 1.0 - inversesqrt(1.0 + vec2(a, b));
  float psi = textureLod(psiTexture, u * psiMap.x + psiMap.y, 0.0).r;
#else
  float psi = psiExact(a, b, zeta);
#endif
  return vec4(front.rgb * (1.0 - psi) + back.rgb * (psi - zeta), 1.0 - zeta);
#endif
}

void main()
{
#ifdef PPI_PERSPECTIVE
  vec3 o = eyeVC;
  vec3 d = positionVC - eyeVC;
  vec4 A = cellBary;
  vec4 B = vec4(d, 0.0) * barycentric;
  vec4 valueA = cellValue;
  vec4 valueB = faceValue;
  vec2 scalarNearA = cellScalarNear;
  vec2 scalarNearB = faceScalarNear;
#else
  vec3 o = positionVC;
  vec3 d = eyeVC;
  vec4 A = vec4(o, 1.0) * barycentric;
  vec4 B = cellBary;
  vec4 valueA = faceValue;
  vec4 valueB = cellValue;
  vec2 scalarNearA = faceScalarNear;
  vec2 scalarNearB = cellScalarNear;
#endif
  // the cell is where all beta_k = A_k + t B_k >= 0, the view where the near plane's is
  // (B = 0 would make t NaN, which must not reach the selections below: GLSL
  // does not promise that mix() with a boolean mask ignores a NaN operand)
  vec4 t = -A / mix(B, vec4(1.0), equal(B, vec4(0.0)));
#ifdef PPI_PERSPECTIVE
  // the eye exactly in a face plane (A = 0): the ray runs in that plane or
  // leaves it at the eye, behind the near plane: the plane says nothing
  bvec4 usable = notEqual(A, vec4(0.0));
#else
  bvec4 usable = bvec4(true);
#endif
  vec4 entering = mix(vec4(-3.0e38), t, bvec4(vec4(greaterThan(B, vec4(0.0))) * vec4(usable)));
  vec4 leaving = mix(vec4(3.0e38), t, bvec4(vec4(lessThan(B, vec4(0.0))) * vec4(usable)));
  float tIn = max(max(entering.x, entering.y), max(entering.z, entering.w));
  float tOut = min(min(leaving.x, leaving.y), min(leaving.z, leaving.w));
  // a ray parallel to a face plane is inside only where A >= 0 (a ray exactly
  // in a face shared by two cells reaches only the one cell rasterisation
  // gives the pixel to)
  if (any(bvec4(vec4(lessThan(A, vec4(0.0))) * vec4(equal(B, vec4(0.0))))))
  {
    discard;
  }
  if (scalarNearB.y > 0.0)
  {
    tIn = max(tIn, -scalarNearA.y / scalarNearB.y);
  }
  else if (scalarNearB.y < 0.0)
  {
    tOut = min(tOut, -scalarNearA.y / scalarNearB.y);
  }
#ifdef PPI_OPAQUE_DEPTH
  {
    // the opaque surface seen through this pixel, in view coordinates
    float depth = texelFetch(opaqueDepthTexture, ivec2(gl_FragCoord.xy), 0).r;
    if (depth < 1.0)
    {
      vec4 ndc = vec4(gl_FragCoord.xy * viewportScale - 1.0, 2.0 * depth - 1.0, 1.0);
      vec4 view = DCVCMatrix * ndc;
      // the surface point lies on this pixel's ray: stop where the ray reaches its view depth
      float z = view.z / view.w;
      if (d.z < 0.0)
      {
        tOut = min(tOut, (z - o.z) / d.z);
      }
    }
  }
#endif
  if (!(tOut > tIn))
  {
    discard;
  }
  float D = (tOut - tIn) * length(d);
#ifdef PPI_CELL_SCALARS
  vec4 value = valueA + tIn * valueB;
  float zeta = exp(-value.a * D);
  gl_FragData[0] = vec4(value.rgb * (1.0 - zeta), 1.0 - zeta);
#else
  if (nodeRange.x < nodeRange.y)
  {
    // nodes cut this cell: the function is not linear over it
    float sF = scalarNearA.x + tIn * scalarNearB.x;
    float sB = scalarNearA.x + tOut * scalarNearB.x;
#ifdef PPI_SPLIT
    // pieces between consecutive nodes, front to back
    int upper = upperBound(sF, nodeRange.x, nodeRange.y);
    vec4 front = transferFunctionAt(sF, upper);
    vec4 acc = vec4(0.0);
    float lambda = 0.0;
    int step = sB > sF ? 1 : -1;
    int i = sB > sF ? upper : upper - 1;
    if (step < 0 && i >= nodeRange.x && nodePosition(i) >= sF)
    {
      i -= 1; // a node exactly at sF
    }
    for (int k = 0; k < maxPieces; ++k)
    {
      if (i < nodeRange.x || i >= nodeRange.y)
      {
        break;
      }
      float x = nodePosition(i);
      if ((step > 0 && x >= sB) || (step < 0 && x <= sB))
      {
        break;
      }
      float next = (x - sF) / (sB - sF);
      vec4 back = texelFetch(nodeValues, i);
      acc += (1.0 - acc.a) * integrate(front, back, D * (next - lambda));
      front = back;
      lambda = next;
      i += step;
    }
    vec4 back = transferFunctionAt(sB, upperBound(sB, nodeRange.x, nodeRange.y));
    gl_FragData[0] = acc + (1.0 - acc.a) * integrate(front, back, D * (1.0 - lambda));
#else
    // not split (Average mode, or splitting off): the values at both ends only
    gl_FragData[0] = integrate(transferFunctionAt(sF, upperBound(sF, nodeRange.x, nodeRange.y)),
      transferFunctionAt(sB, upperBound(sB, nodeRange.x, nodeRange.y)), D);
#endif
    return;
  }
  // no node inside the cell: colour and attenuation are linear over it
  gl_FragData[0] = integrate(valueA + tIn * valueB, valueA + tOut * valueB, D);
#endif
}
