//VTK::System::Dec
//PPI::Defines
//VTK::Output::Dec
// Composites each pixel's list of fragments (ppiGLFragmentLists: the pixels
// where cells overlap) over the volume image: the segments in the order of
// their cells' midpoints along the ray (pieces of one cell by their own),
// as the reference (ppi::RenderExact) composites every ray. Premultiplied
// output for "over" blending; pixels without a list are left alone.
layout(std430) buffer ppiListHeads
{
  uint listCount;
  uint listOverflow;
  uint heads[];
};
layout(std430) buffer ppiListNodes
{
  uvec4 listNodes[];
};
uniform int listWidth;
in vec2 texCoord;
void main()
{
  uint pixel = uint(gl_FragCoord.y) * uint(listWidth) + uint(gl_FragCoord.x);
  uint i = heads[pixel];
  // (texCoord, outside [0, 1] never, is read so that the quad keeps its attribute)
  if (i >= PPI_LIST_MASKED || texCoord.x < -1.0)
  {
    discard;
  }
  // insertion sort, nearest first: by the cell's key, then the piece's
  float key[PPI_LIST_SORTED];
  float pieceKey[PPI_LIST_SORTED];
  uint node[PPI_LIST_SORTED];
  int n = 0;
  for (; i < PPI_LIST_MASKED && n < PPI_LIST_SORTED; ++n)
  {
    uvec4 h = listNodes[2u * i];
    float k = uintBitsToFloat(h.y);
    float pk = uintBitsToFloat(h.z);
    int j = n;
    for (; j > 0 && (key[j - 1] > k || (key[j - 1] == k && pieceKey[j - 1] > pk)); --j)
    {
      key[j] = key[j - 1];
      pieceKey[j] = pieceKey[j - 1];
      node[j] = node[j - 1];
    }
    key[j] = k;
    pieceKey[j] = pk;
    node[j] = i;
    i = h.x;
  }
  if (i < PPI_LIST_MASKED)
  {
    atomicAdd(listOverflow, 1u); // longer than the sort holds: the rest is left out
  }
  vec4 result = vec4(0.0);
  for (int j = 0; j < n; ++j)
  {
    result += (1.0 - result.a) * uintBitsToFloat(listNodes[2u * node[j] + 1u]);
  }
  gl_FragData[0] = result;
}
