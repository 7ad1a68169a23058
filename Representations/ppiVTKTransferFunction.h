/**
 * @file ppiVTKTransferFunction.h
 * @brief The one conversion of a vtkVolumeProperty and a data array into what
 * the core integrates: the value of each tuple, and the colour/attenuation
 * function as a piecewise-linear ppi::TransferFunction (used by the mapper's
 * upload and by the exact reference, so both see the same function).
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
  /// Dependent components (the property's IndependentComponents off), as
  /// vtkProjectedTetrahedraMapper maps them: 2, colour from component 0
  /// (Component) and opacity from component 1; 4, direct RGBA
  /// (RGBTauValues); 0, independent.
  int Dependent = 0;
  bool operator==(const ScalarSelection& o) const
  {
    return this->Component == o.Component && this->Magnitude == o.Magnitude &&
      this->Dependent == o.Dependent;
  }
};

/// The selection for array under property. false with a message for one that
/// cannot be rendered (a component beyond the array, RGBCOLORS mode,
/// dependent components of other than 2 or 4 components, 4 of a type other
/// than unsigned char or float).
bool SelectScalars(
  vtkVolumeProperty* property, vtkDataArray* array, ScalarSelection& selection, std::string& error);

/// values[i] = the selected value of tuple ids[i] (all tuples when ids is
/// nullptr), in double.
void ScalarValues(vtkDataArray* array, const ScalarSelection& selection,
  const std::vector<vtkIdType>* ids, std::vector<double>& values);

/**
 * Direct RGBA (4 dependent components): per tuple r, g, b in [0, 1] (an
 * unsigned char array divided by 255, a float array clamped) and tau =
 * TauFromOpacity(alpha, unitDistance, convention), at most MaximumTau; a NaN
 * component gives NaN (the cells using it are not drawn). Of tuples ids[i]
 * (all tuples when ids is nullptr), 4 values each.
 */
void RGBTauValues(vtkDataArray* array, double unitDistance, Attenuation convention,
  std::vector<double>& values, const std::vector<vtkIdType>* ids = nullptr);

/// Which of the property's functions a transfer function follows: both (one
/// scalar), or, for two dependent components, the colour alone (attenuation
/// 0) or the opacity alone (colour white), each with its own nodes only.
enum class Part
{
  ColourAndOpacity,
  Colour,
  Opacity
};

/// How closely the piecewise-linear function follows the property's own:
/// colour within this (absolute, per channel), opacity within
/// SampleOpacityTolerance times the largest opacity involved.
constexpr double SampleColourTolerance = 1.0 / 4096.0;
constexpr double SampleOpacityTolerance = 1e-3;

/// Sub-intervals per interval with the logarithmic convention, where tau is
/// not linear in the opacity.
constexpr int LogarithmicSubdivisions = 32;

/**
 * The property's colour and opacity as the piecewise-linear function of the
 * scalar that the GPU and the reference integrate. The colour is the
 * continuous vtkColorTransferFunction the user defined, evaluated as its
 * GetColor evaluates it (its colour space: RGB, HSV, Lab, CIEDE2000,
 * Diverging, Step; its scale, linear or log10; midpoint and sharpness); for a
 * vtkDiscretizableColorTransferFunction, the continuous function underneath
 * its bands. The opacity is vtkPiecewiseFunction::GetValue (midpoint,
 * sharpness, log scale). Nodes: the union of the colour and opacity nodes;
 * each interval is bisected (in log10 of the scalar with a log scale) until
 * the straight line between its ends is within SampleColourTolerance and
 * SampleOpacityTolerance of the function at seven points inside, or until
 * it is 1/maxSamples of the whole range (a step). An RGB function without
 * midpoint/sharpness is thus used node by node. tau = opacity /
 * ScalarOpacityUnitDistance, or -ln(1 - opacity) / unit distance with the
 * logarithmic convention (opacity 1: tau = +inf), then made piecewise linear
 * on LogarithmicSubdivisions sub-nodes per interval. dataRange extends the
 * domain where the function differs outside its nodes (clamping off, above-
 * and below-range colours). Returns false with a message for an invalid
 * property (unit distance <= 0).
 */
bool TransferFunctionFromProperty(vtkVolumeProperty* property, const double dataRange[2],
  Attenuation convention, int maxSamples, TransferFunction& tf, std::string& error,
  Part part = Part::ColourAndOpacity);
}

#endif
