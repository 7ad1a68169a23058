// libppiRenderPLOT3D: ppi-render's PLOT3D reader (VTK::IOParallel, which
// brings MPI), loaded only for PLOT3D input. See ppiRenderInput.h.
#include "ppiRenderInput.h"

#include "vtkMultiBlockDataSet.h"
#include "vtkMultiBlockPLOT3DReader.h"
#include "vtkNew.h"

extern "C" __attribute__((visibility("default"))) vtkDataObject* ppiRenderReadPLOT3D(
  const ppirender::InputOptions& o, std::string& error)
{
  error = "cannot read PLOT3D " + o.File + " + " + o.SecondFile;
  vtkNew<vtkMultiBlockPLOT3DReader> reader;
  reader->SetXYZFileName(o.File.c_str());
  reader->SetQFileName(o.SecondFile.c_str());
  reader->AutoDetectFormatOn();
  reader->SetScalarFunctionNumber(o.Plot3DFunction);
  reader->Update();
  vtkMultiBlockDataSet* blocks = reader->GetOutput();
  if (!blocks || blocks->GetNumberOfBlocks() == 0 || !blocks->GetBlock(0))
  {
    return nullptr;
  }
  blocks->Register(nullptr);
  return blocks;
}
