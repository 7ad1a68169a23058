//VTK::System::Dec
//PPI::Defines
// Projects one piece of a tetrahedron (the whole cell, or the part of it
// between two transfer-function nodes): fetches its corners, builds its
// barycentric half-spaces in view coordinates and emits only the faces
// through which view rays leave the cell, their outline moved out by a
// fraction of a pixel. Each pixel there thus gets exactly one fragment per
// piece, and the fragment shader finds the segment, or finds that the ray
// misses the cell: that exact test, not the rasteriser, decides coverage.
layout(points) in;
layout(triangle_strip, max_vertices = 6) out;

uniform samplerBuffer pointTexture;  // xyz: model coordinates (re-centred), w: point scalar
uniform usamplerBuffer tetTexture;   // four point ids per cell
uniform usamplerBuffer pieceTexture; // back to front: cell, interval (| clip flag)
#ifdef PPI_CELL_SCALARS
uniform samplerBuffer cellScalarTexture;
#endif
uniform samplerBuffer nodePositions; // sorted scalar values of the transfer function's nodes
uniform samplerBuffer nodeValues;    // rgb, tau at each node
uniform int nodeCount;
uniform mat4 MCVCMatrix; // model (re-centred) to view
uniform mat4 VCDCMatrix; // view to clip
uniform vec2 viewportHalfSize; // half this image's size: normalized device coordinates to pixels
uniform vec3 eyeVC;      // perspective: the eye; parallel: the direction of view
uniform vec4 nearPlaneVC; // inside where dot(xyz, x) + w >= 0

// Along the ray x(sigma) = x + sigma d through a fragment's point x on an exit
// face's plane (perspective: d = x - eye, the eye at sigma = -1; parallel:
// d = the direction of view), each quantity q below (the barycentric
// half-spaces, the scalar, the near plane) is q(x) + sigma q'. q(x) is linear
// over the face and interpolated from its exact values where the face's
// corners are drawn (the half-spaces: 0 or 1 at the corners, the same
// combinations of 0 and 1 where the coverage margin moves them, below; the
// face's own exactly 0); q' comes from the cell: perspective,
// q' = q(x) - q(eye) with q(eye) flat; parallel, q' itself is flat. Where the
// ray leaves the cell through this face the exit is at sigma = 0 and the
// segment's length is measured from there, so its precision scales with the
// cell, not with the distance to the camera.
out vec3 positionVC;
out vec4 faceBary;          // beta_k(x), k = 0..3: the fragment's barycentric coordinates
flat out vec4 cellBary;     // perspective: beta_k(eye); parallel: its rate along d
out vec2 faceScalarNear;    // the scalar and the near plane's function at x
flat out vec2 cellScalarNear; // ... at the eye (perspective) or their rate along d
// The interval of the transfer function this piece integrates: between nodes
// j-1 and j colour and attenuation are linear in the scalar.
flat out vec4 interval;     // x_{j-1}, 1 / (x_j - x_{j-1}), clip bounds (cut cells)
flat out vec4 intervalValue0; // rgb, tau at x_{j-1}
flat out vec4 intervalValue1; // rgb, tau at x_j
flat out int intervalIndex;  // j
#if defined(PPI_TWO_SCALARS) || defined(PPI_DIRECT_RGBA)
// Dependent components: a second vec4 per point, linear in the cell like the
// scalar (PPI_TWO_SCALARS: x the opacity scalar; PPI_DIRECT_RGBA: r, g, b, tau).
uniform samplerBuffer pointValueTexture;
out vec4 faceValue;       // at x
flat out vec4 cellValue;  // at the eye (perspective) or its rate along d
#endif
#ifdef PPI_ISOSURFACES
// The isosurface this piece composites: the one at its lower bound x_{j-1}
// (a cut cell's piece above an iso value), else none (opacity 0).
uniform samplerBuffer nodeSurfaces; // rgb, opacity of the isosurface at each node
flat out vec4 surface;
#endif
#ifdef PPI_SHADE
// Lighting (ppi::ShadeSurface), flat per cell, done here once per piece: the
// normal is the cell's scalar gradient turned towards the eye's side of the
// surface, the view direction that from the cell's centroid, the lights
// directional; the lit colour replaces the surface's.
uniform vec4 material; // ambient, diffuse, specular, specular power
#if PPI_LIGHT_COUNT > 0
uniform vec3 lightDirections[PPI_LIGHT_COUNT]; // where each light travels (view coordinates, unit)
uniform vec3 lightColours[PPI_LIGHT_COUNT];    // diffuse colour x intensity
#endif
#endif

// The coverage move of one corner h (see main): the coefficients c of
// h' = h + sum_j c_j (h - j) over the other corners j. uses: the exit faces
// using h; o: the corner across; toJ: the projected edges' lengths (pixels);
// perAreaJ: margin / twice the projected area of the face opposite each j;
// w, perWj: clip w of h and 1 / that of each j.
vec3 coverageMove(int uses, int o, ivec3 j, vec3 toJ, vec3 perAreaJ, float w, vec3 perWj)
{
  // along h - j: margin / the distance of r1 from line (h, r2) and of r2
  // from line (h, r1), r1 and r2 the two corners other than h and j
  vec3 q1 = toJ.zxy * perAreaJ.yzx, q2 = toJ.yzx * perAreaJ.zxy;
  bvec3 isO = equal(j, ivec3(o));
  vec3 c = uses == 1 ? mix(mix(q2, q1, equal(j.yzx, ivec3(o))), vec3(0.0), isO)
                     : (uses == 2 ? mix(vec3(0.0), max(q1, q2), isO) : vec3(0.0));
  c = min(c, vec3(PPI_COVERAGE_MAX_MOVE));
  // perspective moves the screen point by c_j w_j / w' (w' that of h'):
  // the coefficients that move it by c
  float drawnW = w / max(1.0 - dot(c, w * perWj - 1.0), 0.5);
  return c * drawnW * perWj;
}

void main()
{
  uvec2 piece = texelFetch(pieceTexture, gl_PrimitiveIDIn).xy;
  int cell = int(piece.x);
  int j = int(piece.y & ~PPI_PIECE_CLIP);
  bool clip = (piece.y & PPI_PIECE_CLIP) != 0u;
  uvec4 ids = texelFetch(tetTexture, cell);
  vec4 p[4];
  p[0] = texelFetch(pointTexture, int(ids.x));
  p[1] = texelFetch(pointTexture, int(ids.y));
  p[2] = texelFetch(pointTexture, int(ids.z));
  p[3] = texelFetch(pointTexture, int(ids.w));
  vec3 v[4];
  vec4 clipPos[4];
  for (int k = 0; k < 4; ++k)
  {
    v[k] = (MCVCMatrix * vec4(p[k].xyz, 1.0)).xyz;
    clipPos[k] = VCDCMatrix * vec4(v[k], 1.0);
  }
  mat3 edges = mat3(v[1] - v[0], v[2] - v[0], v[3] - v[0]);
  float det = determinant(edges);
  if (!(abs(det) > 0.0))
  {
    return; // zero volume: nothing to integrate
  }
  // beta_k(x) = dot(B[k].xyz, x) + B[k].w, 1 at corner k, 0 on the opposite face
  mat3 inv = transpose(inverse(edges)); // columns = rows of the inverse
  vec4 B[4];
  B[1] = vec4(inv[0], -dot(inv[0], v[0]));
  B[2] = vec4(inv[1], -dot(inv[1], v[0]));
  B[3] = vec4(inv[2], -dot(inv[2], v[0]));
  B[0] = vec4(0.0, 0.0, 0.0, 1.0) - B[1] - B[2] - B[3];
#ifdef PPI_CELL_SCALARS
  float cellScalar = texelFetch(cellScalarTexture, cell).r;
  if (isnan(cellScalar) || isinf(cellScalar))
  {
    return; // no defined value: not rendered
  }
  vec4 S = vec4(0.0, 0.0, 0.0, cellScalar);
#else
  vec4 corner = vec4(p[0].w, p[1].w, p[2].w, p[3].w);
  if (any(isnan(corner)) || any(isinf(corner)))
  {
    return; // no defined field: not rendered
  }
  vec4 S = p[0].w * B[0] + p[1].w * B[1] + p[2].w * B[2] + p[3].w * B[3];
#endif
#if defined(PPI_TWO_SCALARS) || defined(PPI_DIRECT_RGBA)
#if defined(PPI_CELL_SCALARS)
  // dependent components of cell data: the cell's r, g, b, tau at every corner
  vec4 cellRGBTau = texelFetch(pointValueTexture, cell);
  mat4 values = mat4(cellRGBTau, cellRGBTau, cellRGBTau, cellRGBTau);
#else
  // column k: corner k's values
  mat4 values = mat4(texelFetch(pointValueTexture, int(ids.x)),
    texelFetch(pointValueTexture, int(ids.y)), texelFetch(pointValueTexture, int(ids.z)),
    texelFetch(pointValueTexture, int(ids.w)));
#endif
  if (any(isnan(values[0] + values[1] + values[2] + values[3])) ||
    any(isinf(values[0] + values[1] + values[2] + values[3])))
  {
    return; // no defined field: not rendered
  }
#endif
  int i0 = clamp(j - 1, 0, nodeCount - 1);
  int i1 = clamp(j, 0, nodeCount - 1);
  float x0 = texelFetch(nodePositions, i0).r;
  float x1 = texelFetch(nodePositions, i1).r;
  vec4 intervalOut = vec4(x0, j > 0 && j < nodeCount && x1 > x0 ? 1.0 / (x1 - x0) : 0.0,
    clip && j > 0 ? x0 : -3.0e38, clip && j < nodeCount ? x1 : 3.0e38);
  vec4 value0 = texelFetch(nodeValues, i0);
  vec4 value1 = texelFetch(nodeValues, i1);
#ifdef PPI_ISOSURFACES
  vec4 surfaceOut = clip && j > 0 ? texelFetch(nodeSurfaces, i0) : vec4(0.0);
#endif
#ifdef PPI_SHADE
  {
    // the plane s = x_{j-1}: the eye lies on the side where s (at the eye) is
    // below the value if and only if the normal points down the gradient
    float gradientLength = length(S.xyz);
    vec3 normal = gradientLength > 0.0 ? S.xyz / gradientLength : vec3(0.0);
#ifdef PPI_PERSPECTIVE
    normal = dot(S.xyz, eyeVC) + S.w < x0 ? -normal : normal;
    vec3 toEye = eyeVC - 0.25 * (v[0] + v[1] + v[2] + v[3]);
    toEye = length(toEye) > 0.0 ? normalize(toEye) : normal;
#else
    normal = dot(normal, -eyeVC) < 0.0 ? -normal : normal;
    vec3 toEye = -eyeVC;
#endif
    vec3 diffuse = vec3(0.0);
    vec3 specular = vec3(0.0);
#if PPI_LIGHT_COUNT > 0
    for (int l = 0; l < PPI_LIGHT_COUNT; ++l)
    {
      vec3 L = lightDirections[l];
      float nl = dot(normal, L);
      float df = max(0.0, -nl);
      float rv = dot(L - 2.0 * nl * normal, toEye);
      float sf = df > 0.0 && rv > 0.0 ? pow(max(rv, 1.0e-30), material.w) : 0.0;
      diffuse += df * lightColours[l];
      specular += sf * lightColours[l];
    }
#endif
    surfaceOut.rgb = clamp(material.x * surfaceOut.rgb + material.y * surfaceOut.rgb * diffuse +
      material.z * specular, 0.0, 1.0);
  }
#endif
  mat4 bary = mat4(B[0], B[1], B[2], B[3]);
  mat4 scalarNear = mat4(S, nearPlaneVC, vec4(0.0), vec4(0.0));
  // The cell part of every ray quantity (see the outputs above):
  // perspective, its value at the eye; parallel, its rate along the view.
#ifdef PPI_PERSPECTIVE
  vec4 cell4 = vec4(eyeVC, 1.0);
#else
  vec4 cell4 = vec4(eyeVC, 0.0);
#endif
  vec4 baryCell = cell4 * bary;
#if defined(PPI_TWO_SCALARS) || defined(PPI_DIRECT_RGBA)
  vec4 valueCell = values * baryCell; // sum_k values_k beta_k at the eye (or its rate)
#endif
#ifdef PPI_PERSPECTIVE
  // An eye exactly in a face plane (an axis-aligned camera on a grid plane)
  // must give exactly beta = 0 at the eye for that face in both cells that share it, so a
  // ray in that plane is never claimed by neither or both: decide it with the
  // face's corners in a canonical order (by point id), which both cells
  // evaluate identically; elsewhere keep the more accurate plane value.
  uint pid[4] = uint[4](ids.x, ids.y, ids.z, ids.w);
  for (int k = 0; k < 4; ++k)
  {
    int a = (k + 1) % 4, b = (k + 2) % 4, c = (k + 3) % 4;
    if (pid[a] > pid[b]) { int t = a; a = b; b = t; }
    if (pid[b] > pid[c]) { int t = b; b = c; c = t; }
    if (pid[a] > pid[b]) { int t = a; a = b; b = t; }
    if (dot(v[a] - eyeVC, cross(v[b] - eyeVC, v[c] - eyeVC)) == 0.0)
    {
      baryCell[k] = 0.0;
    }
  }
#endif
  vec2 scalarNearCell = (cell4 * scalarNear).xy;
  // rays leave the cell through face k (opposite corner k) where beta_k falls
  // along them: perspective, where the eye is inside its plane (A > 0); parallel, B < 0
#ifdef PPI_PERSPECTIVE
  bvec4 exits = greaterThan(baryCell, vec4(0.0));
#else
  bvec4 exits = lessThan(baryCell, vec4(0.0));
#endif
  // the exit faces as one triangle strip: one face (3 corners), two sharing
  // an edge (4), three around the corner opposite the entry face (5), or all
  // four (6: the eye inside the cell)
  int count = int(exits.x) + int(exits.y) + int(exits.z) + int(exits.w);
  int strip[6];
  int n = 0;
  // for each corner, the corner across the footprint: the odd one out
  // (inside the footprint), or with two exit faces the other end of the
  // footprint's diagonal through it
  ivec4 across = ivec4(0);
  if (count == 4)
  {
    strip = int[6](0, 1, 2, 3, 0, 1);
    n = 6;
  }
  else if (count == 1 || count == 3)
  {
    // the odd one out: the exit face (count 1) or the entry face (count 3)
    int k = 0;
    for (int i = 1; i < 4; ++i)
    {
      if (exits[i] == (count == 1))
      {
        k = i;
      }
    }
    int a = (k + 1) % 4, b = (k + 2) % 4, c = (k + 3) % 4;
    across = ivec4(k);
    if (count == 1)
    {
      strip = int[6](a, b, c, 0, 0, 0);
      n = 3;
    }
    else
    {
      strip = int[6](b, a, k, c, b, 0); // faces opposite c, b and a
      n = 5;
    }
  }
  else if (count == 2)
  {
    // exit faces k1, k2 share the edge (p, q): strip k2, p, q, k1
    int k1 = -1, k2 = -1, p = -1, q = -1;
    for (int i = 0; i < 4; ++i)
    {
      if (exits[i])
      {
        k2 = k1;
        k1 = i;
      }
      else
      {
        q = p;
        p = i;
      }
    }
    strip = int[6](k2, p, q, k1, 0, 0);
    n = 4;
    for (int i = 0; i < 4; ++i)
    {
      across[i] = i == k1 ? k2 : i == k2 ? k1 : i == p ? q : p;
    }
  }
  // Coverage. The rasteriser snaps vertices to a sub-pixel grid, so a pixel
  // centre that close to the footprint's outline (the convex hull of the
  // projected corners) may fall on either side of it, and where a face is
  // nearly edge-on the chord of such a ray is long. So every outline edge
  // moves out by PPI_COVERAGE_MARGIN pixels and the fragment shader's exact
  // test decides. Each outline corner h moves along the cell's own lines, so
  // every exit face keeps its plane (o: the corner across, u, v: the others,
  // h's neighbours on the outline):
  //   used by one exit face (h, u, v): h' = h + c_u (h - u) + c_v (h - v),
  //   in the face's plane;
  //   used by two (their common edge h-o): h' = h + c_o (h - o), on the
  //   edge's line, in both faces' planes: one point for both.
  // Every attribute is affine, so h' takes the same combination of the
  // corners' values: its barycentrics are the weights themselves, and the
  // exit face's stays exactly 0. Each coefficient is what moves the outline
  // edge it pushes out by the margin (margin / the distance of the other
  // corner from that edge's line), perspective included, at most 4: a face
  // whose projection is narrower than a quarter of the margin gets 4 times
  // its width. Corners inside the outline stay. Nothing moves where the eye
  // is inside the cell (4 exit faces), a corner is behind the eye, or a face
  // plane contains view rays (the eye in it, or parallel to the view): the
  // rasteriser's tie rule gives those rays to exactly one of its two cells.
  const mat4 I = mat4(1.0);
  vec2 screen[4];
  vec4 w = vec4(clipPos[0].w, clipPos[1].w, clipPos[2].w, clipPos[3].w);
  vec4 perW = 1.0 / w;
  bool expand = count < 4 && all(notEqual(baryCell, vec4(0.0))) && all(greaterThan(w, vec4(0.0)));
  for (int k = 0; k < 4; ++k)
  {
    screen[k] = clipPos[k].xy * (perW[k] * viewportHalfSize); // pixels
    expand = expand && all(lessThan(abs(screen[k]), vec2(1.0e7)));
  }
  // margin / twice each face's projected area (face m: opposite corner m),
  // and each edge's projected length
  vec2 e01 = screen[1] - screen[0], e02 = screen[2] - screen[0], e03 = screen[3] - screen[0];
  vec2 e12 = screen[2] - screen[1], e13 = screen[3] - screen[1];
  vec4 area = abs(vec4(e12.x * e13.y - e12.y * e13.x, e02.x * e03.y - e02.y * e03.x,
    e01.x * e03.y - e01.y * e03.x, e01.x * e02.y - e01.y * e02.x));
  vec4 perArea = PPI_COVERAGE_MARGIN / max(area, vec4(1.0e-30));
  float l01 = length(e01), l02 = length(e02), l03 = length(e03), l12 = length(e12),
        l13 = length(e13), l23 = length(screen[3] - screen[2]);
  vec3 c0 = coverageMove(count - int(exits.x), across.x, ivec3(1, 2, 3), vec3(l01, l02, l03),
    perArea.yzw, w.x, perW.yzw);
  vec3 c1 = coverageMove(count - int(exits.y), across.y, ivec3(2, 3, 0), vec3(l12, l13, l01),
    perArea.zwx, w.y, perW.zwx);
  vec3 c2 = coverageMove(count - int(exits.z), across.z, ivec3(3, 0, 1), vec3(l23, l02, l12),
    perArea.wxy, w.z, perW.wxy);
  vec3 c3 = coverageMove(count - int(exits.w), across.w, ivec3(0, 1, 2), vec3(l03, l13, l23),
    perArea.xyz, w.w, perW.xyz);
  c0 = expand ? c0 : vec3(0.0);
  c1 = expand ? c1 : vec3(0.0);
  c2 = expand ? c2 : vec3(0.0);
  c3 = expand ? c3 : vec3(0.0);
  // column h: where corner h is drawn, as a combination of the corners
  mat4 weights = mat4(1.0 + c0.x + c0.y + c0.z, -c0.x, -c0.y, -c0.z,
    -c1.z, 1.0 + c1.x + c1.y + c1.z, -c1.x, -c1.y,
    -c2.y, -c2.z, 1.0 + c2.x + c2.y + c2.z, -c2.x,
    -c3.x, -c3.y, -c3.z, 1.0 + c3.x + c3.y + c3.z);
  // each corner as drawn: its values plus the move, as differences from the
  // corner (exactly the corner's where it does not move)
  vec4 nearValue = vec4(dot(nearPlaneVC, vec4(v[0], 1.0)), dot(nearPlaneVC, vec4(v[1], 1.0)),
    dot(nearPlaneVC, vec4(v[2], 1.0)), dot(nearPlaneVC, vec4(v[3], 1.0)));
  vec3 drawnVC[4];
  vec4 drawnClip[4];
  vec2 drawnScalarNear[4];
#if defined(PPI_TWO_SCALARS) || defined(PPI_DIRECT_RGBA)
  vec4 drawnValue[4];
#endif
  for (int k = 0; k < 4; ++k)
  {
    vec4 move = weights[k] - I[k];
#if defined(PPI_TWO_SCALARS) || defined(PPI_DIRECT_RGBA)
    drawnValue[k] = values[k] + mat4(values[0] - values[k], values[1] - values[k],
      values[2] - values[k], values[3] - values[k]) * move;
#endif
    drawnVC[k] = v[k] + mat4x3(v[0] - v[k], v[1] - v[k], v[2] - v[k], v[3] - v[k]) * move;
    drawnClip[k] = clipPos[k] + mat4(clipPos[0] - clipPos[k], clipPos[1] - clipPos[k],
      clipPos[2] - clipPos[k], clipPos[3] - clipPos[k]) * move;
#ifdef PPI_CELL_SCALARS
    drawnScalarNear[k] = vec2(cellScalar, nearValue[k] + dot(nearValue - nearValue[k], move));
#else
    drawnScalarNear[k] = vec2(corner[k] + dot(corner - corner[k], move),
      nearValue[k] + dot(nearValue - nearValue[k], move));
#endif
  }
  for (int i = 0; i < n; ++i)
  {
    int c = strip[i];
    positionVC = drawnVC[c];
    faceBary = weights[c];
    cellBary = baryCell;
    faceScalarNear = drawnScalarNear[c];
    cellScalarNear = scalarNearCell;
    interval = intervalOut;
    intervalValue0 = value0;
    intervalValue1 = value1;
    intervalIndex = j;
#if defined(PPI_TWO_SCALARS) || defined(PPI_DIRECT_RGBA)
    faceValue = drawnValue[c];
#if defined(PPI_CELL_SCALARS)
    cellValue = values[0]; // constant: the cell's own
#else
    cellValue = valueCell;
#endif
#endif
#ifdef PPI_ISOSURFACES
    surface = surfaceOut;
#endif
    gl_Position = drawnClip[c];
    EmitVertex();
  }
}
