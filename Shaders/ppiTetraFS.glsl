//VTK::System::Dec
//PPI::Defines
//VTK::Output::Dec
// Integrates the ray segment through one tetrahedron: exact entry and exit
// (Cyrus-Beck on the barycentric half-spaces and the near plane), scalars at
// both ends, colour and attenuation from the transfer function, then
//   PPI_MODE 1: partial pre-integration with the Psi table,
//   PPI_MODE 0: the average colour/attenuation approximation.
// Output is premultiplied RGBA for back-to-front "over" blending.
in vec3 positionVC;
flat in vec4 bary0;
flat in vec4 bary1;
flat in vec4 bary2;
flat in vec4 bary3;
flat in vec4 scalarPlane;

uniform vec3 eyeVC;        // perspective: the eye; parallel: the direction of view
uniform vec4 nearPlaneVC;  // inside where dot(xyz, x) + w >= 0
uniform sampler2D transferFunctionTexture; // rgb: colour, a: attenuation per unit length
uniform vec2 transferFunctionMap;          // texture coordinate = s * x + y
uniform sampler2D psiTexture;
uniform vec2 psiMap;                        // texture coordinate = u * x + y

void clipHalfSpace(vec4 plane, vec3 o, vec3 d, inout float tIn, inout float tOut)
{
  float A = dot(plane.xyz, o) + plane.w;
  float B = dot(plane.xyz, d);
  if (B > 0.0)
  {
    tIn = max(tIn, -A / B);
  }
  else if (B < 0.0)
  {
    tOut = min(tOut, -A / B);
  }
  else if (A < 0.0)
  {
    tOut = -3.0e38;
  }
}

void main()
{
#ifdef PPI_PERSPECTIVE
  vec3 o = eyeVC;
  vec3 d = positionVC - eyeVC;
#else
  vec3 o = positionVC;
  vec3 d = eyeVC;
#endif
  float tIn = -3.0e38;
  float tOut = 3.0e38;
  clipHalfSpace(bary0, o, d, tIn, tOut);
  clipHalfSpace(bary1, o, d, tIn, tOut);
  clipHalfSpace(bary2, o, d, tIn, tOut);
  clipHalfSpace(bary3, o, d, tIn, tOut);
  clipHalfSpace(nearPlaneVC, o, d, tIn, tOut);
  if (!(tOut > tIn))
  {
    discard;
  }
  float sF = dot(scalarPlane.xyz, o + tIn * d) + scalarPlane.w;
  float sB = dot(scalarPlane.xyz, o + tOut * d) + scalarPlane.w;
  float D = (tOut - tIn) * length(d);
  vec4 front = textureLod(transferFunctionTexture, vec2(sF * transferFunctionMap.x + transferFunctionMap.y, 0.5), 0.0);
  vec4 back = textureLod(transferFunctionTexture, vec2(sB * transferFunctionMap.x + transferFunctionMap.y, 0.5), 0.0);
  float a = front.a * D;
  float b = back.a * D;
  float zeta = exp(-0.5 * (a + b));
#if PPI_MODE == 0
  vec3 color = 0.5 * (front.rgb + back.rgb) * (1.0 - zeta);
#else
  vec2 u = 1.0 - inversesqrt(1.0 + vec2(a, b));
  float psi = textureLod(psiTexture, u * psiMap.x + psiMap.y, 0.0).r;
  vec3 color = front.rgb * (1.0 - psi) + back.rgb * (psi - zeta);
#endif
  gl_FragData[0] = vec4(color, 1.0 - zeta);
}
