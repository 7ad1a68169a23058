//VTK::System::Dec
//VTK::Output::Dec
// Blends the float volume image (premultiplied) over the renderer's framebuffer.
// The quad covers the renderer's viewport, so texCoord hits texel centres.
in vec2 texCoord;
uniform sampler2D volumeTexture;
void main()
{
  gl_FragData[0] = texture(volumeTexture, texCoord);
}
