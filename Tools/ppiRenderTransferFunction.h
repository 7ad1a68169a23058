/**
 * @file ppiRenderTransferFunction.h
 * @brief ppi-render's transfer functions: a small JSON file or a named preset.
 *
 * JSON format (every key but "color" and "opacity" optional):
 * @code
 * {
 *   "color":   [[x, r, g, b], ...],   // colour nodes, r g b in [0, 1]
 *   "opacity": [[x, a], ...],         // scalar opacity nodes, a in [0, 1]
 *   "normalized": false,              // true: x in [0, 1] spans "range"
 *   "range": [lo, hi],                // for normalized x; default: the data range
 *   "unit_distance": 0.61,            // ScalarOpacityUnitDistance (default: diagonal / 20)
 *   "color_space": "rgb"              // rgb | lab | hsv | diverging
 * }
 * @endcode
 * Presets are normalized functions over the data range (or --tf-range).
 */
#ifndef ppiRenderTransferFunction_h
#define ppiRenderTransferFunction_h

#include "vtkSmartPointer.h"
#include "vtkVolumeProperty.h"

#include <string>
#include <vector>

namespace ppirender
{
struct TransferFunctionSpec
{
  struct Node
  {
    double X, V[3];
  };
  std::vector<Node> Color;   ///< x, r, g, b
  std::vector<Node> Opacity; ///< x, a (V[0])
  bool Normalized = true;
  bool HasRange = false;
  double Range[2] = { 0, 1 };
  double UnitDistance = 0; ///< <= 0: not given
  std::string ColorSpace = "rgb";
  std::string Source; ///< "preset cool-warm", "file tf.json"
};

/// The preset names, for --help and error messages.
std::vector<std::string> PresetNames();
bool PresetTransferFunction(const std::string& name, TransferFunctionSpec& spec, std::string& error);
bool ReadTransferFunction(const std::string& file, TransferFunctionSpec& spec, std::string& error);

/**
 * The volume property: spec's nodes, normalized ones mapped onto the spec's
 * range, else tfRange (if given, lo < hi), else dataRange; unit distance from
 * unitDistance (> 0), else the spec, else fallbackUnitDistance.
 */
vtkSmartPointer<vtkVolumeProperty> MakeVolumeProperty(const TransferFunctionSpec& spec,
  const double dataRange[2], const double* tfRange, double unitDistance,
  double fallbackUnitDistance, std::string& summary);
}

#endif
