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
uniform samplerBuffer nodePositions; // sorted scalar values of the transfer-function nodes
uniform samplerBuffer nodeValues;    // rgb, tau at each node
uniform int nodeCount;
uniform mat4 MCVCMatrix; // model (re-centred) to view
uniform mat4 VCDCMatrix; // view to clip
uniform vec3 eyeVC;      // perspective: the eye; parallel: the direction of view

out vec3 positionVC;
flat out mat4 barycentric;  // columns: the half-spaces beta_k(x) = dot(xyz, x) + w
flat out vec4 scalarPlane;  // s(x) = dot(xyz, x) + w
flat out mat4 cornerValues; // columns: rgb, tau of the transfer function at the corners
flat out ivec2 nodeRange;   // the nodes strictly inside the cell's scalar range

// index of the first node with position > s (nodeCount if none)
int upperBound(float s)
{
  int lo = 0;
  int hi = nodeCount;
  while (lo < hi)
  {
    int mid = (lo + hi) / 2;
    if (texelFetch(nodePositions, mid).r > s)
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

// index of the first node with position >= s
int lowerBound(float s)
{
  int lo = 0;
  int hi = nodeCount;
  while (lo < hi)
  {
    int mid = (lo + hi) / 2;
    if (texelFetch(nodePositions, mid).r >= s)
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

// the piecewise-linear transfer function, exactly
vec4 transferFunction(float s)
{
  int upper = upperBound(s);
  if (upper == 0)
  {
    return texelFetch(nodeValues, 0);
  }
  if (upper >= nodeCount)
  {
    return texelFetch(nodeValues, nodeCount - 1);
  }
  float x0 = texelFetch(nodePositions, upper - 1).r;
  float x1 = texelFetch(nodePositions, upper).r;
  return mix(texelFetch(nodeValues, upper - 1), texelFetch(nodeValues, upper), (s - x0) / (x1 - x0));
}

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
  vec4 value = transferFunction(cellScalar);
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
  mat4 values = mat4(transferFunction(p[0].w), transferFunction(p[1].w),
    transferFunction(p[2].w), transferFunction(p[3].w));
  float lo = min(min(p[0].w, p[1].w), min(p[2].w, p[3].w));
  float hi = max(max(p[0].w, p[1].w), max(p[2].w, p[3].w));
  ivec2 inside = ivec2(upperBound(lo), lowerBound(hi));
#endif
  mat4 bary = mat4(B[0], B[1], B[2], B[3]);
  for (int k = 0; k < 4; ++k)
  {
#ifdef PPI_PERSPECTIVE
    bool exitFace = dot(B[k].xyz, eyeVC) + B[k].w > 0.0;
#else
    bool exitFace = dot(B[k].xyz, eyeVC) < 0.0;
#endif
    if (!exitFace)
    {
      continue;
    }
    for (int c = 1; c < 4; ++c)
    {
      vec3 corner = v[(k + c) % 4];
      positionVC = corner;
      barycentric = bary;
      scalarPlane = S;
      cornerValues = values;
      nodeRange = inside;
      gl_Position = VCDCMatrix * vec4(corner, 1.0);
      EmitVertex();
    }
    EndPrimitive();
  }
}
