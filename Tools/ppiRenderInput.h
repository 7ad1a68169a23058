/**
 * @file ppiRenderInput.h
 * @brief ppi-render's input: any data set VTK reads, as a tetrahedral
 * vtkUnstructuredGrid with one scalar array made active.
 */
#ifndef ppiRenderInput_h
#define ppiRenderInput_h

#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <string>

namespace ppirender
{
struct InputOptions
{
  std::string File;
  std::string SecondFile;   ///< PLOT3D q file
  std::string Array;        ///< "" = the active scalars (point, then cell), else the first array
  std::string Association;  ///< "", "point" or "cell"
  std::string Component;    ///< "" or "magnitude" (default for vectors), or a component index
  int Plot3DFunction = 100; ///< PLOT3D scalar function (100: density)
  int TimeStep = 0;         ///< Exodus time step
};

struct Input
{
  vtkSmartPointer<vtkUnstructuredGrid> Grid; ///< tetrahedra, the chosen scalars active
  std::string Format;                        ///< reader used
  std::string ArrayName;
  bool CellData = false;
  double Range[2] = { 0, 1 };
  vtkIdType InputCells = 0; ///< cells before tetrahedralization
  bool Tetrahedralized = false;
};

/**
 * A reader module's entry point (extern "C", see ppiRenderReaders.cxx): the
 * data read (a new reference) or nullptr with error. VTK's own error messages
 * are collected by ppi-render's output window and appended by the caller.
 */
using ReaderFunction = vtkDataObject* (*)(const InputOptions& options, std::string& error);

/// Reads, tetrahedralizes and selects the scalars. false: error (one line).
bool ReadInput(const InputOptions& options, Input& input, std::string& error);

/**
 * Writes a copy of an ASCII AVS UCD file that VTK 9.2's vtkAVSucdReader
 * reads without crashing: component lines trimmed, every data label given a
 * units field ("density," -> "density, none"). Checks the file's structure
 * (counts) on the way; false with error when it is not AVS UCD.
 */
bool SanitizeAVSUCD(const std::string& in, const std::string& out, std::string& error);
}

#endif
