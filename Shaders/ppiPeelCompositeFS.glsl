//VTK::System::Dec
//VTK::Output::Dec
//PPI::Defines
// Inside VTK's dual depth peeling: writes the volume's parts of this peel into
// the pass's targets as vtkDualDepthPeelingPass expects them of a volume
// (PreReplaceVolumetricShaderValues): the part behind this peel's layers into
// target 0 (the pass blends it over what it has behind), the part in front
// under the front layers peeled so far into target 1 (the pass keeps the
// larger values: MAX blending). PPI_PEEL_INIT, PPI_PEEL_PEELING or
// PPI_PEEL_BLENDING: the pass's stage. The quad covers the pass's viewport.
in vec2 texCoord;
uniform sampler2D volumeBack;  // the segments' parts behind the layers (premultiplied)
uniform sampler2D volumeFront; // ... in front of them
uniform sampler2D outerDepthTex;
uniform sampler2D lastFrontColorTex;
uniform sampler2D depthRangeTex;
void main()
{
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec4 back = texture(volumeBack, texCoord);
#ifdef PPI_PEEL_BLENDING
  if (texelFetch(depthRangeTex, pixel, 0).x == -1.0 || back == vec4(0.0))
  {
    discard; // peeled already, or no volume here
  }
  gl_FragData[0] = back;
#else
  vec4 front = texture(volumeFront, texCoord);
  if (back == vec4(0.0) && front == vec4(0.0))
  {
    discard; // no volume here: the targets keep what they hold
  }
#ifdef PPI_PEEL_INIT
  gl_FragData[0] = back;
  gl_FragData[1] = front;
#else
  if (texelFetch(outerDepthTex, pixel, 0).x == -1.0)
  {
    discard; // peeled already
  }
  // the front layers so far hold 1 - alpha (for MAX blending): under them
  vec4 last = texelFetch(lastFrontColorTex, pixel, 0);
  last.a = 1.0 - last.a;
  gl_FragData[0] = back;
  gl_FragData[1] = vec4(last.a * front.rgb + last.rgb, 1.0 - last.a * (1.0 - front.a));
#endif
#endif
}
