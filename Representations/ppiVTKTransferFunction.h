/**
 * @file ppiVTKTransferFunction.h
 * @brief The one conversion of a vtkVolumeProperty into the core's
 * piecewise-linear colour/attenuation function (used by the mapper's texture
 * and by the exact reference, so both see the same function).
 */
#ifndef ppiVTKTransferFunction_h
#define ppiVTKTransferFunction_h

#include "ppiTransferFunction.h"

#include <string>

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
bool TransferFunctionFromProperty(vtkVolumeProperty* property, const double dataRange[2],
  Attenuation convention, int shapedSamples, TransferFunction& tf, std::string& error);
}

#endif
