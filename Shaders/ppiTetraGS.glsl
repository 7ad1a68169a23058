//VTK::System::Dec
//PPI::Defines
// Projects one piece of a tetrahedron (the whole cell, or the part of it
// between two transfer-function nodes): fetches its corners, builds its
// barycentric half-spaces in view coordinates and emits only the faces
// through which view rays leave the cell. Each covered pixel thus gets
// exactly one fragment per piece, and the fragment shader finds the segment.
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
uniform vec3 eyeVC;      // perspective: the eye; parallel: the direction of view
uniform vec4 nearPlaneVC; // inside where dot(xyz, x) + w >= 0

// Along the ray x(sigma) = x + sigma d through a fragment's point x on an exit
// face (perspective: d = x - eye, the eye at sigma = -1; parallel: d = the
// direction of view), each quantity q below (the barycentric half-spaces, the
// scalar, the near plane) is q(x) + sigma q'. q(x) is linear over the face and
// interpolated from its exact values at the corners (the half-spaces: 0 or 1);
// q' comes from the cell: perspective, q' = q(x) - q(eye) with q(eye) flat;
// parallel, q' itself is flat. The exit is at sigma = 0 and the segment's
// length is measured from there, so its precision scales with the cell, not
// with the distance to the camera.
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
  for (int k = 0; k < 4; ++k)
  {
    v[k] = (MCVCMatrix * vec4(p[k].xyz, 1.0)).xyz;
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
  }
  for (int i = 0; i < n; ++i)
  {
    int c = strip[i];
    vec3 corner = v[c];
    positionVC = corner;
    faceBary = vec4(equal(ivec4(0, 1, 2, 3), ivec4(c)));
    cellBary = baryCell;
#ifdef PPI_CELL_SCALARS
    faceScalarNear = vec2(cellScalar, dot(nearPlaneVC, vec4(corner, 1.0)));
#else
    faceScalarNear = vec2(p[c].w, dot(nearPlaneVC, vec4(corner, 1.0)));
#endif
    cellScalarNear = scalarNearCell;
    interval = intervalOut;
    intervalValue0 = value0;
    intervalValue1 = value1;
    intervalIndex = j;
#ifdef PPI_ISOSURFACES
    surface = surfaceOut;
#endif
    gl_Position = VCDCMatrix * vec4(corner, 1.0);
    EmitVertex();
  }
}
