//PPI::Defines
// Stage 0 writes the mask of the pixels that keep a list (the mask pass
// marked them in the heads) into a texture, which the list pass reads: a
// texture fetch per fragment, not a storage-buffer read. Stage 1 composites each pixel's list of fragments (ppiGLFragmentLists: the pixels
// where cells overlap) over the volume image: the segments in the order of
// their cells' midpoints along the ray (pieces of one cell by their own),
// as the reference (ppi::RenderExact) composites every ray. Premultiplied
// image ("over"); pixels without a list are left alone. A compute shader, one
// invocation per pixel: drawn as a quad (or a clipped triangle) the pixels
// along the primitives' shared edge came out wrong on llvmpipe, where the sort
// below writes to the lists.
//PPI::ListNodes
uniform int listWidth;
uniform int listHeight;
uniform int listStage;                          // 0: the mask from the heads, 1: composite
layout(rgba32f) uniform image2D volumeImage;    // stage 1
layout(r8) uniform writeonly image2D maskImage; // stage 0: 1 where a pixel keeps a list
layout(local_size_x = 8, local_size_y = 8) in;
void main()
{
  ivec2 xy = ivec2(gl_GlobalInvocationID.xy);
  if (xy.x >= listWidth || xy.y >= listHeight)
  {
    return;
  }
  uint pixel = uint(xy.y) * uint(listWidth) + uint(xy.x);
  uint head = heads[pixel];
  if (listStage == 0)
  {
    imageStore(maskImage, xy, vec4(head != PPI_LIST_END ? 1.0 : 0.0));
    return;
  }
  if (head >= PPI_LIST_MASKED)
  {
    return;
  }
  // the pixel's list sorted in place, farthest first (insertion into a
  // second list: the lists come nearest first, as the cells were drawn, so an
  // insertion is short), in the total order (cell key, piece key, node)
  uint sorted = PPI_LIST_END;
  for (uint i = head; i < PPI_LIST_MASKED;)
  {
    uvec4 h = listLoad(i, 0u);
    float k = uintBitsToFloat(h.y);
    float pk = uintBitsToFloat(h.z);
    uint previous = PPI_LIST_END;
    uint at = sorted;
    while (at != PPI_LIST_END)
    {
      uvec4 a = listLoad(at, 0u);
      float ak = uintBitsToFloat(a.y);
      float apk = uintBitsToFloat(a.z);
      if (ak < k || (ak == k && (apk < pk || (apk == pk && at < i))))
      {
        break; // at is nearer than i: i goes before it
      }
      previous = at;
      at = a.x;
    }
    listStoreNext(i, at);
    if (previous == PPI_LIST_END)
    {
      sorted = i;
    }
    else
    {
      listStoreNext(previous, i);
    }
    i = h.x;
  }
  // composited back to front
  vec4 result = vec4(0.0);
  for (uint i = sorted; i != PPI_LIST_END; i = listLoad(i, 0u).x)
  {
    vec4 c = uintBitsToFloat(listLoad(i, 1u));
    result = c + (1.0 - c.a) * result;
  }
  vec4 image = imageLoad(volumeImage, xy);
  imageStore(volumeImage, xy, result + (1.0 - result.a) * image);
}
