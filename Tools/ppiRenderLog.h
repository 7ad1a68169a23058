/**
 * @file ppiRenderLog.h
 * @brief ppi-render's VTK output window: VTK's multi-line error and warning
 * reports are collected and condensed to one line each, so that the tool
 * can fail with a single clear error line.
 */
#ifndef ppiRenderLog_h
#define ppiRenderLog_h

#include "vtkOutputWindow.h"

#include <string>
#include <vector>

namespace ppirender
{
class OutputWindow : public vtkOutputWindow
{
public:
  static OutputWindow* New();
  vtkTypeMacro(OutputWindow, vtkOutputWindow);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void DisplayText(const char* text) override;

  /// Errors and warnings since the last Take* call, one line each.
  std::string TakeErrors();
  std::vector<std::string> TakeWarnings();

  /// Installs the window as VTK's output window (once per process).
  static OutputWindow* Install();

protected:
  OutputWindow() = default;
  ~OutputWindow() override = default;

private:
  OutputWindow(const OutputWindow&) = delete;
  void operator=(const OutputWindow&) = delete;

  std::vector<std::string> Errors, Warnings;
};

/// "vtkXMLReader (0x55d0): Error opening file x" -> "vtkXMLReader: Error opening file x",
/// several lines joined with "; ", file/line prefixes dropped.
std::string CondenseVTKMessage(const std::string& text);
}

#endif
