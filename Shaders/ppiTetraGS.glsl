//VTK::System::Dec
//PPI::Defines
// Projects one tetrahedron: fetches its corners, builds its barycentric
// half-spaces in view coordinates and emits only the faces through which
// view rays leave the cell. Each covered pixel thus gets exactly one fragment
// per cell, and the fragment shader finds the whole ray segment.
layout(points) in;
layout(triangle_strip, max_vertices = 12) out;

uniform samplerBuffer pointTexture;  // xyz: model coordinates (re-centred), w: point scalar
uniform usamplerBuffer tetTexture;   // four point ids per cell
uniform usamplerBuffer orderTexture; // cell ids, back to front
#ifdef PPI_CELL_SCALARS
uniform samplerBuffer cellScalarTexture;
#endif
uniform samplerBuffer pointValueTexture; // rgb, tau of the transfer function at each point (cell: per cell)
uniform usamplerBuffer pointNodeTexture; // per point: first node > s, first node >= s
uniform mat4 MCVCMatrix; // model (re-centred) to view
uniform mat4 VCDCMatrix; // view to clip
uniform vec3 eyeVC;      // perspective: the eye; parallel: the direction of view
uniform vec4 nearPlaneVC; // inside where dot(xyz, x) + w >= 0

// Along the ray x(t) = o + t d of a fragment (perspective: o = eye, d = x - eye;
// parallel: o = x, d = the direction of view), every quantity below is
// A + t B. One of A and B is the same for the whole cell, the other is linear
// in the point x on the face, so it interpolates exactly: the fragment shader
// gets both without any per-fragment matrix work.
//   cell*: the part that is constant over the cell (flat)
//   face*: the part that varies linearly over the face (interpolated)
// (perspective: cell = A, face = B; parallel: cell = B, face = A)
// The barycentric half-spaces themselves stay per-fragment work: an
// interpolated B_k per plane would describe a slightly different ray for each
// plane, which costs accuracy where D -> 0 at silhouettes.
out vec3 positionVC;
flat out mat4 barycentric;  // columns: beta_k(x) = dot(xyz, x) + w
flat out vec4 cellBary;     // the half-spaces' cell part
flat out vec4 cellValue;    // rgb, tau (valid where no node cuts the cell)
out vec4 faceValue;
flat out vec2 cellScalarNear; // the scalar and the near plane
out vec2 faceScalarNear;
flat out ivec2 nodeRange;   // the nodes strictly inside the cell's scalar range

void main()
{
  int cell = int(texelFetch(orderTexture, gl_PrimitiveIDIn).r);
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
  vec4 value = texelFetch(pointValueTexture, cell);
  mat4 values = mat4(value, value, value, value);
  ivec2 inside = ivec2(0, 0);
#else
  vec4 corner = vec4(p[0].w, p[1].w, p[2].w, p[3].w);
  if (any(isnan(corner)) || any(isinf(corner)))
  {
    return; // no defined field: not rendered
  }
  vec4 S = p[0].w * B[0] + p[1].w * B[1] + p[2].w * B[2] + p[3].w * B[3];
  // Between nodes the transfer function is linear, and so are colour and
  // attenuation over a cell that no node cuts: the corner values then give
  // them anywhere in the cell. Cells that nodes cut are split per fragment.
  // (evaluated per point on the CPU whenever the function or the scalars change)
  mat4 values = mat4(texelFetch(pointValueTexture, int(ids.x)), texelFetch(pointValueTexture, int(ids.y)),
    texelFetch(pointValueTexture, int(ids.z)), texelFetch(pointValueTexture, int(ids.w)));
  uvec2 n0 = texelFetch(pointNodeTexture, int(ids.x)).xy;
  uvec2 n1 = texelFetch(pointNodeTexture, int(ids.y)).xy;
  uvec2 n2 = texelFetch(pointNodeTexture, int(ids.z)).xy;
  uvec2 n3 = texelFetch(pointNodeTexture, int(ids.w)).xy;
  // nodes strictly inside (min s, max s): from the first node > min to the first >= max
  ivec2 inside = ivec2(int(min(min(n0.x, n1.x), min(n2.x, n3.x))), int(max(max(n0.y, n1.y), max(n2.y, n3.y))));
#endif
  mat4 bary = mat4(B[0], B[1], B[2], B[3]);
  mat4 scalarNear = mat4(S, nearPlaneVC, vec4(0.0), vec4(0.0));
  // The cell part of every ray quantity (see the outputs above):
  // perspective: A, its value at the eye; parallel: B, its slope along the view.
#ifdef PPI_PERSPECTIVE
  vec4 cell4 = vec4(eyeVC, 1.0);
#else
  vec4 cell4 = vec4(eyeVC, 0.0);
#endif
  vec4 baryCell = cell4 * bary;
#ifdef PPI_PERSPECTIVE
  // An eye exactly in a face plane (an axis-aligned camera on a grid plane)
  // must give exactly A = 0 for that face in both cells that share it, so a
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
  vec4 valueCell = values * baryCell;
  vec2 scalarNearCell = (cell4 * scalarNear).xy;
  for (int k = 0; k < 4; ++k)
  {
    // rays leave the cell through face k where beta_k falls along them:
    // perspective, where the eye is inside its plane (A > 0); parallel, B < 0
#ifdef PPI_PERSPECTIVE
    bool exitFace = baryCell[k] > 0.0;
#else
    bool exitFace = baryCell[k] < 0.0;
#endif
    if (!exitFace)
    {
      continue;
    }
    for (int c = 1; c < 4; ++c)
    {
      vec3 corner = v[(k + c) % 4];
      // the face part: perspective, B towards this corner; parallel, A at it
#ifdef PPI_PERSPECTIVE
      vec4 face4 = vec4(corner - eyeVC, 0.0);
#else
      vec4 face4 = vec4(corner, 1.0);
#endif
      positionVC = corner;
      barycentric = bary;
      cellBary = baryCell;
      cellValue = valueCell;
      faceValue = values * (face4 * bary);
      cellScalarNear = scalarNearCell;
      faceScalarNear = (face4 * scalarNear).xy;
      nodeRange = inside;
      gl_Position = VCDCMatrix * vec4(corner, 1.0);
      EmitVertex();
    }
    EndPrimitive();
  }
}
