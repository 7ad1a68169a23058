/**
 * @file ppiRenderTransferFunction.h
 * @brief ppi-render's transfer functions: a JSON file (ppi-render's own small
 * format, or a preset exported from ParaView's Color Map Editor) or a named
 * preset (ppi-render's own, or any of ParaView's).
 *
 * ppi-render's own JSON format (every key but "color" and "opacity" optional):
 * @code
 * {
 *   "color":   [[x, r, g, b], ...],   // colour nodes, r g b in [0, 1]
 *   "opacity": [[x, a], ...],         // scalar opacity nodes, a in [0, 1]
 *   "normalized": false,              // true: x in [0, 1] spans "range"
 *   "range": [lo, hi],                // for normalized x; default: the data range
 *   "unit_distance": 0.61,            // ScalarOpacityUnitDistance (default: diagonal / 20)
 *   "color_space": "rgb"              // rgb | lab | hsv | diverging | ciede2000 | step
 * }
 * @endcode
 * ParaView's format (its preset files, and what the Color Map Editor
 * exports): a list holding one object, or that object, with "RGBPoints"
 * [x, r, g, b, ...], "ColorSpace" (RGB, HSV, Lab, Diverging, Lab/CIEDE2000,
 * Step), "HSVWrap", "UseLogScale", "Points" [x, opacity, midpoint,
 * sharpness, ...], "AboveRangeColor"/"UseAboveRangeColor",
 * "BelowRangeColor"/"UseBelowRangeColor"; "Name", "NanColor" and other keys
 * are read and not used (cells with NaN are not drawn). Categorical presets
 * ("IndexedColors") are refused: they colour annotated values, not a
 * continuous scalar.
 *
 * Presets are normalized functions over the data range (or --tf-range):
 * ParaView's are rescaled as its ApplyPreset(rescale) does, each function's
 * nodes from their own range onto the target one (in log10 with a log
 * scale), with ParaView's default opacity (a ramp from 0 to 1) where the
 * preset has none. A ParaView file keeps its own values unless --tf-range
 * is given (then it is rescaled the same way).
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
    double Midpoint = 0.5, Sharpness = 0.0;
  };
  std::vector<Node> Color;   ///< x, r, g, b
  std::vector<Node> Opacity; ///< x, a (V[0]), midpoint, sharpness
  bool Normalized = true;    ///< own format: x in [0, 1] over the range
  bool HasRange = false;
  double Range[2] = { 0, 1 };
  double UnitDistance = 0;        ///< <= 0: not given
  std::string ColorSpace = "rgb"; ///< rgb | lab | hsv | diverging | ciede2000 | step
  /// ParaView's semantics: absolute nodes, rescaled (each function from its
  /// own range) onto the target range when there is one; see Rescale.
  bool ParaView = false;
  bool Rescale = false;  ///< ParaView: onto the data range even without --tf-range (presets)
  bool HSVWrap = true;   ///< vtkColorTransferFunction's default; ParaView's is off
  bool LogScale = false; ///< ParaView's UseLogScale: colour and opacity in log10
  bool UseAboveRangeColor = false, UseBelowRangeColor = false;
  double AboveRangeColor[3] = { 0, 0, 0 }, BelowRangeColor[3] = { 0, 0, 0 };
  std::vector<std::string> Warnings; ///< printed as ppi-render warnings
  std::string Source;                ///< "preset cool-warm", "file tf.json"
};

/// ppi-render's own presets ("name: help"), for --help and error messages.
std::vector<std::string> PresetNames();
/// The names of ParaView's presets ppi-render was built with (empty without
/// ParaView), categorical ones marked " (categorical)".
std::vector<std::string> ParaViewPresetNames();
/// A preset by name: ppi-render's own, else ParaView's (exact name, else the
/// only one equal to it ignoring case).
bool PresetTransferFunction(
  const std::string& name, TransferFunctionSpec& spec, std::string& error);
bool ReadTransferFunction(const std::string& file, TransferFunctionSpec& spec, std::string& error);

/**
 * The volume property: spec's nodes, normalized ones mapped onto the spec's
 * range, else tfRange (if given, lo < hi), else dataRange; ParaView ones as
 * described above; unit distance from unitDistance (> 0), else the spec, else
 * fallbackUnitDistance. nullptr with an error for a function that cannot be
 * made (a log scale over a range that is not positive).
 */
vtkSmartPointer<vtkVolumeProperty> MakeVolumeProperty(const TransferFunctionSpec& spec,
  const double dataRange[2], const double* tfRange, double unitDistance,
  double fallbackUnitDistance, std::string& summary, std::string& error);
}

#endif
