// The per-pixel lists' storage (ppiGLFragmentLists), for both shaders that
// use it: heads (two counters, then one head per pixel) and the fragments,
// two uvec4 each (next, cell key, piece key, 0; rgba bits), in one buffer
// bound as PPI_LIST_BLOCKS storage blocks of listPerBlock fragments each (one
// block may hold less than the buffer: 128 MiB, 4M fragments, on llvmpipe).
layout(std430) buffer ppiListHeads
{
  uint listCount;
  uint listUnused;
  uint heads[];
};
layout(std430) buffer ppiListNodes0 { uvec4 listNodes0[]; };
layout(std430) buffer ppiListNodes1 { uvec4 listNodes1[]; };
layout(std430) buffer ppiListNodes2 { uvec4 listNodes2[]; };
layout(std430) buffer ppiListNodes3 { uvec4 listNodes3[]; };
uniform uint listPerBlock;

// part 0 or 1 of fragment i
uvec4 listLoad(uint i, uint part)
{
  uint b = i / listPerBlock;
  uint k = 2u * (i - b * listPerBlock) + part;
  return b == 0u ? listNodes0[k] : (b == 1u ? listNodes1[k] : (b == 2u ? listNodes2[k] : listNodes3[k]));
}

void listStore(uint i, uint part, uvec4 value)
{
  uint b = i / listPerBlock;
  uint k = 2u * (i - b * listPerBlock) + part;
  if (b == 0u)
  {
    listNodes0[k] = value;
  }
  else if (b == 1u)
  {
    listNodes1[k] = value;
  }
  else if (b == 2u)
  {
    listNodes2[k] = value;
  }
  else
  {
    listNodes3[k] = value;
  }
}

// fragment i's next
void listStoreNext(uint i, uint next)
{
  uint b = i / listPerBlock;
  uint k = 2u * (i - b * listPerBlock);
  if (b == 0u)
  {
    listNodes0[k].x = next;
  }
  else if (b == 1u)
  {
    listNodes1[k].x = next;
  }
  else if (b == 2u)
  {
    listNodes2[k].x = next;
  }
  else
  {
    listNodes3[k].x = next;
  }
}
