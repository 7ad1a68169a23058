/**
 * @file ppiVTKTransferFunction.h
 * @brief The one conversion of a vtkVolumeProperty into the core's
 * piecewise-linear colour/attenuation function (used by the mapper's texture
 * and by the exact reference, so both see the same function).
 */
#ifndef ppiVTKTransferFunction_h
#define ppiVTKTransferFunction_h

#include "ppiTransferFunction.h"

#include "vtkType.h"

#include <string>
#include <vector>

class vtkDataArray;
class vtkVolumeProperty;

namespace ppi
{
/// Sub-intervals per transfer-function interval with the logarithmic
/// convention, where tau is not linear between nodes.
constexpr int LogarithmicSubdivisions = 32;

/**
 * tau = opacity / ScalarOpacityUnitDistance, or -ln(1 - opacity) / unit distance
 * (opacity 1: tau = +inf) with the logarithmic convention, which is then made
 * piecewise linear on LogarithmicSubdivisions sub-nodes per interval (the
 * function both the GPU and the reference integrate). Nodes are the union of the colour
 * and opacity nodes; a function with non-default midpoint/sharpness is sampled
 * at shapedSamples + 1 nodes instead. dataRange extends the domain when clamping is off.
 * Returns false with a message for an invalid property (unit distance <= 0).
 */
/**
 * Which value of each tuple of a (possibly multi-component) array is
 * volume-rendered, as VTK's projected-tetrahedra mapper and ParaView's
 * Coloring choose it: one-component arrays give their value; otherwise the
 * colour function's VectorMode: MAGNITUDE the Euclidean norm of all
 * components, COMPONENT the component VectorComponent. A grey (one-channel)
 * property takes component 0.
 */
struct ScalarSelection
{
  int Component = 0;      ///< COMPONENT mode: this component
  bool Magnitude = false; ///< MAGNITUDE mode (arrays of more than one component)
  bool operator==(const ScalarSelection& o) const
  {
    return this->Component == o.Component && this->Magnitude == o.Magnitude;
  }
};

/// The selection for array under property. false with a message for one that
/// cannot be rendered (a component beyond the array, RGBCOLORS mode).
bool SelectScalars(vtkVolumeProperty* property, vtkDataArray* array, ScalarSelection& selection,
  std::string& error);

/// values[i] = the selected value of tuple ids[i] (all tuples when ids is
/// nullptr), in double.
void ScalarValues(vtkDataArray* array, const ScalarSelection& selection,
  const std::vector<vtkIdType>* ids, std::vector<double>& values);

bool TransferFunctionFromProperty(vtkVolumeProperty* property, const double dataRange[2],
  Attenuation convention, int shapedSamples, TransferFunction& tf, std::string& error);
}

#endif
