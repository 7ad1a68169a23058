/**
 * @file ppiVTKTransferFunction.h
 * @brief The one conversion of a vtkVolumeProperty into the core's
 * piecewise-linear colour/attenuation function (used by the mapper's texture
 * and by the exact reference, so both see the same function).
 */
#ifndef ppiVTKTransferFunction_h
#define ppiVTKTransferFunction_h

#include "ppiReference.h"

#include <string>

class vtkVolumeProperty;

namespace ppi
{
/**
 * tau = opacity / ScalarOpacityUnitDistance. Nodes are the union of the colour
 * and opacity nodes; a function with non-default midpoint/sharpness is sampled
 * at 4096 nodes instead. dataRange extends the domain when clamping is off.
 * Returns false with a message for an invalid property (unit distance <= 0).
 */
bool TransferFunctionFromProperty(vtkVolumeProperty* property, const double dataRange[2],
  TransferFunction& tf, std::string& error);
}

#endif
