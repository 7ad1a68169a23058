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
uniform mat4 MCVCMatrix; // model (re-centred) to view
uniform mat4 VCDCMatrix; // view to clip
uniform vec3 eyeVC;      // perspective: the eye; parallel: the direction of view

out vec3 positionVC;
flat out vec4 bary0;
flat out vec4 bary1;
flat out vec4 bary2;
flat out vec4 bary3;
flat out vec4 scalarPlane;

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
  vec4 S = vec4(0.0, 0.0, 0.0, texelFetch(cellScalarTexture, cell).r);
#else
  vec4 S = p[0].w * B[0] + p[1].w * B[1] + p[2].w * B[2] + p[3].w * B[3];
#endif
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
      bary0 = B[0];
      bary1 = B[1];
      bary2 = B[2];
      bary3 = B[3];
      scalarPlane = S;
      gl_Position = VCDCMatrix * vec4(corner, 1.0);
      EmitVertex();
    }
    EndPrimitive();
  }
}
